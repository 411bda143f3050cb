// The inspector's card: one inspected pixel's values as small tables, the GPU's read-back and the
// CPU mirror's value side by side, in the order the shader computes them (noise → height →
// normals → layers → lights → colour), and the bump magnifier (thesis Figs 7 and 16).

import type { Inspection } from '../../inspect/inspection';

type Cell = string | number | boolean | null | undefined | readonly number[];

function fmt(v: Cell): string {
  if (v === null || v === undefined) return '—';
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (typeof v === 'string') return v;
  if (typeof v === 'number') return Number.isInteger(v) && Math.abs(v) < 1e6 ? String(v) : v.toPrecision(4);
  return `(${v.map((x) => x.toPrecision(3)).join(', ')})`;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, text?: string, className?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (className) e.className = className;
  return e;
}

/** A table with a caption, a header row and rows of cells (first cell a row header). */
function table(caption: string, head: string[], rows: Cell[][]): HTMLTableElement {
  const t = el('table');
  t.append(el('caption', caption));
  const hr = el('tr');
  for (const h of head) {
    const th = el('th', h);
    th.scope = 'col';
    hr.append(th);
  }
  t.append(el('thead'));
  t.tHead!.append(hr);
  const body = el('tbody');
  for (const r of rows) {
    const tr = el('tr');
    r.forEach((c, i) => {
      if (i === 0) {
        const th = el('th', fmt(c));
        th.scope = 'row';
        tr.append(th);
      } else tr.append(el('td', fmt(c)));
    });
    body.append(tr);
  }
  t.append(body);
  return t;
}

export function renderCard(card: HTMLElement, r: Inspection, close: () => void): void {
  const header = el('div', undefined, 'inspector-head');
  header.append(el('h2', `Pixel ${r.x}, ${r.y}`));
  const closeButton = el('button', 'Close');
  closeButton.type = 'button';
  closeButton.setAttribute('aria-label', 'Close the pixel inspector card');
  closeButton.addEventListener('click', close);
  header.append(closeButton);
  const parts: HTMLElement[] = [header];
  const cpu = r.cpu;
  if (!r.covered) {
    parts.push(el('p', 'Background: no surface at this pixel.'));
    card.replaceChildren(...parts);
    return;
  }
  parts.push(el('p', `GPU read-back of the same shader variant (${r.gpu.pages} passes, ${r.gpu.ms.toFixed(0)} ms) beside the CPU mirror (src/math).`, 'inspector-note'));
  if (r.blend) {
    const b = r.blend;
    const behind = b.behind.opaque ? `the opaque surface (${fmt(b.behind.opaque.world)})` : 'the floor or background';
    parts.push(el('p', `Blended (glass): ${b.layers.length} surface${b.layers.length > 1 ? 's' : ''} over ${behind}. The tables below describe the front one; the screen colour is each premultiplied colour over the rest: L₀ + (1 − a₀)(L₁ + … + behind).`, 'inspector-note'));
    parts.push(table('Blended surfaces, front first', ['', 'alpha', 'own sRGB', '× alpha', 'depth'], [
      ...b.layers.map((l, i): Cell[] => [i === 0 ? 'front' : `behind it ${i}`, l.alpha, l.srgb, l.premultiplied, l.depth]),
      ['what they cover', null, b.behind.srgb, null, null],
      ['on screen', b.coverage, r.color.srgb, null, null],
    ]));
  }
  if (r.noise) {
    parts.push(table('Noise at p', ['', 'GPU', 'CPU'], [
      ['position p', r.position, null],
      ['pixel footprint', r.footprint, null],
      ['fBm', r.noise.fbm, cpu?.noise?.fbm],
      ['turbulence', r.noise.turbulence, cpu?.noise?.turbulence],
      ['marble', r.noise.marble, cpu?.noise?.marble],
    ]));
    parts.push(table(`Octaves (a·w·n sums to fBm)${r.noise.exact ? '' : '; GPU n read from the fast noise volume, CPU n the exact noise'}`, ['i', 'frequency', 'amplitude', 'band-limit w', 'n GPU', 'n CPU'], r.noise.octaves.map((o, i) => [
      i, o.frequency, o.amplitude, o.weight, o.value, cpu?.noise?.octaves[i]?.value,
    ])));
    parts.push(table('Height', ['', 'GPU', 'CPU'], [
      ['fractal f', r.fractal, cpu?.fractal],
      ['threshold', r.threshold, null],
      ['h = min(threshold, f)', r.height, cpu?.height],
      ['clamped by the threshold', r.clamped, cpu?.clamped],
    ]));
  }
  if (r.normal) {
    parts.push(table('Normals', ['', 'GPU', 'CPU'], [
      ['geometric', r.normal.geometric, null],
      ['before the bump', r.normal.shading, null],
      ['bumped', r.normal.bumped, cpu?.normal.bumped],
    ]));
  }
  if (r.layers && r.material) {
    parts.push(table('Layers (weight, mask included)', ['', 'GPU', 'CPU'], [
      ['dirt', r.layers.dirt, cpu?.layers.dirt],
      ['worn roughness', r.layers.roughness, cpu?.layers.roughness],
      ['albedo noise', r.layers.albedo, cpu?.layers.albedo],
      ['metallic noise', r.layers.metallic, cpu?.layers.metallic],
      ['relief colour', r.layers.relief, cpu?.layers.relief],
    ]));
    parts.push(table('Material', ['', 'before layers', 'GPU', 'CPU'], [
      ['albedo (linear)', r.material.base.albedo, r.material.albedo, cpu?.material.albedo],
      ['roughness', r.material.base.roughness, r.material.roughness, cpu?.material.roughness],
      ['metallic', r.material.base.metallic, r.material.metallic, cpu?.material.metallic],
    ]));
  }
  if (r.lights.length) {
    const rows: Cell[][] = [];
    for (const l of r.lights) {
      const c = cpu?.lights[l.light - 1];
      rows.push([`${l.light}${l.on ? '' : ' (off)'} GPU`, l.NdotL, l.D, l.G, l.F, l.kd, l.contribution]);
      rows.push([`${l.light} CPU`, c?.NdotL, c?.D, c?.G, c?.F, c?.kd, c?.contribution]);
    }
    parts.push(table('Lights (Cook-Torrance)', ['light', 'N·L', 'D', 'G', 'F', 'k_d', 'contribution'], rows));
  }
  const study = cpu?.study;
  const studyRows: Cell[][] = !study ? [] : study.emission
    ? [[`${study.kind} study: emission (replaces the lit colour)`, null, study.emission]]
    : [[`${study.kind} study${study.reflection ? ': sky reflection (Fresnel)' : ': sets the albedo'}`, null, study.reflection]];
  parts.push(table('Colour', ['', 'GPU', 'CPU'], [
    ...studyRows,
    [r.environment === 'none' ? 'ambient (strength·albedo·AO)' : `environment (${r.environment})`, r.ambient, cpu?.ambient],
    ['emissive (glTF factor × texture)', r.emissive, cpu?.emissive],
    ['linear, before exposure', r.color.linear, cpu?.color.linear],
    [`× exposure ${fmt(r.color.exposure)}`, r.color.exposed, null],
    ['tone-mapped', r.color.toneMapped, cpu?.color.toneMapped],
    ['sRGB 0–255', r.color.srgb, cpu?.color.srgb],
  ]));
  if (r.bump) {
    const b = r.bump;
    parts.push(table('Bump magnifier: neighbour heights', ['', 'left', 'centre', 'right'], b.heights.map((row, j) => [['up', 'centre', 'down'][j], ...row])));
    parts.push(table("Thesis' cross product", ['', 'value'], [
      ['v1 = right − left', b.v1],
      ['v2 = up − down', b.v2],
      ['v1 × v2', b.cross],
      ['thesis normal (world)', b.thesisNormal],
      ['analytic normal (world)', b.analyticNormal],
      ['angle between (°)', b.angle],
    ]));
  }
  if (cpu?.fromGpu.length) parts.push(el('p', `The CPU column takes from the GPU: ${cpu.fromGpu.join(', ')}.`, 'inspector-note'));
  card.replaceChildren(...parts);
}
