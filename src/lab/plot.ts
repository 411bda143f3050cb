// Small canvas-2D plots for the noise lab: line series over a shared x axis, a horizontal
// reference line, a shaded band between a series and a level, lattice markers, and grey-scale
// tiles of a scalar field. No plotting dependency: a few dozen lines do what the lab needs.

export interface Series {
  values: readonly number[];
  color: string;
  width?: number;
  dash?: number[];
  alpha?: number;
  /** dots at the samples instead of a line (values measured elsewhere, e.g. on the GPU) */
  dots?: boolean;
}

export interface PlotSpec {
  x: readonly number[];
  series: readonly Series[];
  /** y range; default: the series' own, padded */
  y?: [number, number];
  /** horizontal lines (e.g. y = 0, the threshold) */
  levels?: readonly { y: number; color: string; dash?: number[]; label?: string }[];
  /** shade where `values` is below `level` (the bump's surviving valleys) */
  below?: { values: readonly number[]; level: number; color: string };
  /** dots at these (x, y) points (lattice values) and short slope ticks (lattice gradients) */
  points?: readonly { x: number; y: number; slope?: number; color: string }[];
  /** vertical grid lines at these x values (lattice points) */
  grid?: readonly number[];
  /** y-axis end labels */
  labels?: boolean;
  /** sample indices where the line starts again (the sample does not follow the one before) */
  breaks?: readonly number[];
}

export const LAB_COLORS = {
  axis: '#555',
  grid: '#333',
  text: '#a8a8a8',
  accent: '#f0a35e',
  blue: '#7fb3ff',
  green: '#8fd694',
  pink: '#f48fb1',
  shade: 'rgba(240, 163, 94, 0.28)',
} as const;

/** Sizes the canvas's backing store to its CSS box × devicePixelRatio (at most 2) and returns a context in CSS pixels. */
export function prepareCanvas(canvas: HTMLCanvasElement, cssWidth: number, cssHeight: number): CanvasRenderingContext2D | null {
  const dpr = Math.min(2, window.devicePixelRatio || 1);
  canvas.style.width = `${cssWidth}px`;
  canvas.style.height = `${cssHeight}px`;
  canvas.width = Math.round(cssWidth * dpr);
  canvas.height = Math.round(cssHeight * dpr);
  const ctx = canvas.getContext('2d');
  ctx?.setTransform(dpr, 0, 0, dpr, 0, 0);
  return ctx;
}

function extent(spec: PlotSpec): [number, number] {
  if (spec.y) return spec.y;
  let lo = Infinity;
  let hi = -Infinity;
  for (const s of spec.series) for (const v of s.values) if (Number.isFinite(v)) (lo = Math.min(lo, v)), (hi = Math.max(hi, v));
  for (const l of spec.levels ?? []) (lo = Math.min(lo, l.y)), (hi = Math.max(hi, l.y));
  if (!Number.isFinite(lo)) return [-1, 1];
  if (hi - lo < 1e-6) return [lo - 0.5, hi + 0.5];
  const pad = (hi - lo) * 0.08;
  return [lo - pad, hi + pad];
}

/** Draws `spec` into the whole of a canvas of CSS size w × h. */
export function drawPlot(ctx: CanvasRenderingContext2D, w: number, h: number, spec: PlotSpec): void {
  const left = spec.labels === false ? 2 : 30;
  const right = w - 2;
  const top = 3;
  const bottom = h - 3;
  const x0 = spec.x[0] ?? 0;
  const x1 = spec.x[spec.x.length - 1] ?? 1;
  const [y0, y1] = extent(spec);
  const X = (x: number): number => left + ((x - x0) / (x1 - x0 || 1)) * (right - left);
  const Y = (y: number): number => bottom - ((y - y0) / (y1 - y0)) * (bottom - top);
  ctx.clearRect(0, 0, w, h);

  ctx.lineWidth = 1;
  ctx.strokeStyle = LAB_COLORS.grid;
  for (const g of spec.grid ?? []) {
    ctx.beginPath();
    ctx.moveTo(X(g), top);
    ctx.lineTo(X(g), bottom);
    ctx.stroke();
  }
  const breaks = new Set(spec.breaks ?? []);
  if (spec.below) {
    const { values, level, color } = spec.below;
    ctx.fillStyle = color;
    for (let j = 0; j + 1 < values.length; j++) {
      if (breaks.has(j + 1) || (values[j] >= level && values[j + 1] >= level)) continue;
      const a = Math.min(values[j], level);
      const b = Math.min(values[j + 1], level);
      ctx.beginPath();
      ctx.moveTo(X(spec.x[j]), Y(level));
      ctx.lineTo(X(spec.x[j]), Y(a));
      ctx.lineTo(X(spec.x[j + 1]), Y(b));
      ctx.lineTo(X(spec.x[j + 1]), Y(level));
      ctx.closePath();
      ctx.fill();
    }
  }
  ctx.strokeStyle = LAB_COLORS.axis;
  ctx.beginPath();
  ctx.moveTo(left, top);
  ctx.lineTo(left, bottom);
  if (y0 < 0 && y1 > 0) {
    ctx.moveTo(left, Y(0));
    ctx.lineTo(right, Y(0));
  }
  ctx.stroke();
  for (const l of spec.levels ?? []) {
    ctx.strokeStyle = l.color;
    ctx.setLineDash(l.dash ?? []);
    ctx.beginPath();
    ctx.moveTo(left, Y(l.y));
    ctx.lineTo(right, Y(l.y));
    ctx.stroke();
    ctx.setLineDash([]);
    if (l.label) {
      ctx.fillStyle = l.color;
      ctx.font = '10px system-ui, sans-serif';
      ctx.fillText(l.label, right - ctx.measureText(l.label).width - 2, Y(l.y) - 3);
    }
  }
  for (const s of spec.series) {
    ctx.strokeStyle = s.color;
    ctx.globalAlpha = s.alpha ?? 1;
    ctx.lineWidth = s.width ?? 1.5;
    ctx.setLineDash(s.dash ?? []);
    ctx.fillStyle = s.color;
    ctx.beginPath();
    if (s.dots) {
      const every = Math.max(1, Math.ceil(s.values.length / 128));
      s.values.forEach((v, j) => {
        if (j % every) return;
        ctx.moveTo(X(spec.x[j]) + 1.5, Y(v));
        ctx.arc(X(spec.x[j]), Y(v), 1.5, 0, Math.PI * 2);
      });
      ctx.fill();
    } else {
      s.values.forEach((v, j) => (j && !breaks.has(j) ? ctx.lineTo(X(spec.x[j]), Y(v)) : ctx.moveTo(X(spec.x[j]), Y(v))));
      ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
  }
  for (const p of spec.points ?? []) {
    ctx.fillStyle = p.color;
    ctx.strokeStyle = p.color;
    ctx.beginPath();
    ctx.arc(X(p.x), Y(p.y), 2.5, 0, Math.PI * 2);
    ctx.fill();
    if (p.slope !== undefined) {
      const dx = (x1 - x0) * 0.03;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.moveTo(X(p.x - dx), Y(p.y - p.slope * dx));
      ctx.lineTo(X(p.x + dx), Y(p.y + p.slope * dx));
      ctx.stroke();
    }
  }
  if (spec.labels !== false) {
    ctx.fillStyle = LAB_COLORS.text;
    ctx.font = '10px system-ui, sans-serif';
    const fmt = (v: number): string => (Math.abs(v) >= 10 ? v.toFixed(0) : v.toFixed(2));
    ctx.fillText(fmt(y1), 1, top + 8);
    ctx.fillText(fmt(y0), 1, bottom);
  }
}

/** A grey-scale tile: value(u, v) for u, v in [0, 1), mapped from [lo, hi] to black–white. */
export function drawTile(ctx: CanvasRenderingContext2D, size: number, lo: number, hi: number, value: (u: number, v: number) => number): void {
  const img = ctx.createImageData(size, size);
  for (let j = 0; j < size; j++)
    for (let i = 0; i < size; i++) {
      const t = (value((i + 0.5) / size, 1 - (j + 0.5) / size) - lo) / (hi - lo || 1);
      const g = Math.round(255 * Math.min(1, Math.max(0, t)));
      const k = 4 * (j * size + i);
      img.data[k] = img.data[k + 1] = img.data[k + 2] = g;
      img.data[k + 3] = 255;
    }
  ctx.putImageData(img, 0, 0);
}
