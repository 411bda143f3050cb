// Comments out of the shipped GLSL: the chunks' headers and notes are for readers of the
// source, not for the driver. Every line keeps its place (a block comment leaves its line
// breaks), so a compile error still names the right file:line. Used by vite.config.ts when it
// inlines src/shaders/**/*.glsl; tests and the noise parity harness read the files as they are.

/** `text` without its // and /* *\/ comments and trailing blanks, line for line. */
export function stripGlslComments(text: string): string {
  // One left-to-right pass, so a "/*" inside a line comment (or "//" inside a block) is inert.
  return text.replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (comment) => comment.replace(/[^\n]/g, '')).replace(/[ \t]+$/gm, '');
}
