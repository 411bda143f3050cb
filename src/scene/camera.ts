/**
 * Orbit camera math (pure, no DOM).
 *
 * The model is normalised to a unit bounding sphere at the origin, so the
 * default camera sits 3.2 units down +Z looking at the origin along −Z.
 *
 * Conventions (all angles in degrees):
 *  - yaw 0, pitch 0  → eye = target + (0, 0, distance), looking down −Z.
 *  - yaw > 0         → the eye swings towards +X.
 *  - pitch > 0       → the eye rises towards +Y.
 */
import { mat4, vec3 } from 'gl-matrix';

export interface CameraState {
  /** Degrees, wrapped to (-180, 180]. */
  yaw: number;
  /** Degrees, clamped to [-89, 89]. */
  pitch: number;
  /** World units from target to eye, clamped to [0.3, 20]. */
  distance: number;
  target: [number, number, number];
  /** Vertical field of view in degrees, clamped to [1, 179]. */
  fovY: number;
}

export const DEFAULT_CAMERA: CameraState = Object.freeze({
  yaw: 0,
  pitch: 0,
  distance: 3.2,
  target: Object.freeze([0, 0, 0]) as unknown as [number, number, number],
  fovY: 45,
}) as CameraState;

export const PITCH_LIMIT = 89;
export const MIN_DISTANCE = 0.3;
export const MAX_DISTANCE = 20;
export const MIN_FOV = 1;
export const MAX_FOV = 179;
/** |target| per axis for a pose from outside (links, files, messages): far beyond any framing. */
export const TARGET_LIMIT = 1000;
/** |yaw| a message may send (it is wrapped anyway; this only refuses nonsense like 1e300). */
export const YAW_LIMIT = 1e6;
/** Fixed clip planes (benchmark contract). */
export const NEAR = 0.1;
export const FAR = 100;

const DEG = Math.PI / 180;
const UP: readonly [number, number, number] = [0, 1, 0];

const clamp = (v: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, v));

/**
 * How much of the viewport each side has covered by something drawn over it (a side panel), as a
 * fraction of the viewport's width (left, right) or height (top, bottom). Fractions, not pixels,
 * so a screenshot at 2× the canvas size frames the model exactly like the screen.
 */
export interface ViewInsets {
  left: number;
  right: number;
  top: number;
  bottom: number;
}

export const NO_INSETS: Readonly<ViewInsets> = Object.freeze({ left: 0, right: 0, top: 0, bottom: 0 });
/** Insets beyond this leave too little to frame in; they are clamped. */
export const MAX_INSET = 0.45;

/**
 * How much to shrink the picture so what fits the full viewport's height (the framing's circle
 * of view) also fits the free part: the free part's shorter side over the viewport's height,
 * never more than 1. A wide desktop with a side panel keeps 1; a narrow one zooms out.
 */
export function freeAreaScale(aspect: number, insets: Readonly<ViewInsets>): number {
  const freeWidth = aspect * (1 - insets.left - insets.right); // in units of the viewport height
  const freeHeight = 1 - insets.top - insets.bottom;
  return Math.min(1, Math.max(0.1, Math.min(freeWidth, freeHeight)));
}

/** Wraps an angle in degrees to (-180, 180]. */
export function wrapDegrees(deg: number): number {
  const r = 180 - ((((180 - deg) % 360) + 360) % 360);
  // Avoid returning -0.
  return r === 0 ? 0 : r;
}

function copyState(s: CameraState): CameraState {
  return { yaw: s.yaw, pitch: s.pitch, distance: s.distance, target: [s.target[0], s.target[1], s.target[2]], fovY: s.fovY };
}

export class OrbitCamera {
  state: CameraState;
  /**
   * The covered parts of the viewport: projection() centres the view in what is left (a lens
   * shift). Not part of the pose (links, home, equals ignore it): it follows the page layout.
   */
  insets: ViewInsets = { ...NO_INSETS };
  /** The state reset() returns to: DEFAULT_CAMERA overlaid with the constructor argument. */
  home: CameraState;

  constructor(state?: Partial<CameraState>) {
    this.state = copyState(DEFAULT_CAMERA);
    this.set(state ?? {});
    this.home = copyState(this.state);
  }

  /** Applies the given fields, clamping/wrapping them. Non-finite values are ignored. */
  set(partial: Partial<CameraState>): void {
    const s = this.state;
    const ok = (v: number | undefined): v is number => typeof v === 'number' && Number.isFinite(v);
    if (ok(partial.yaw)) s.yaw = wrapDegrees(partial.yaw);
    if (ok(partial.pitch)) s.pitch = clamp(partial.pitch, -PITCH_LIMIT, PITCH_LIMIT);
    if (ok(partial.distance)) s.distance = clamp(partial.distance, MIN_DISTANCE, MAX_DISTANCE);
    if (ok(partial.fovY)) s.fovY = clamp(partial.fovY, MIN_FOV, MAX_FOV);
    const t = partial.target;
    if (t && ok(t[0]) && ok(t[1]) && ok(t[2])) s.target = [t[0], t[1], t[2]];
  }

  rotate(dYawDeg: number, dPitchDeg: number): void {
    this.set({ yaw: this.state.yaw + dYawDeg, pitch: this.state.pitch + dPitchDeg });
  }

  /** distance *= factor (factor < 1 moves closer), clamped. Non-positive factors are ignored. */
  zoom(factor: number): void {
    if (!(factor > 0) || !Number.isFinite(factor)) return;
    this.set({ distance: this.state.distance * factor });
  }

  /**
   * Moves the target in the view plane: target += (right·dx + up·dy) · distance·tan(fovY/2).
   * dx = dy = 1 therefore moves the target by half the visible height at the target's depth
   * (i.e. one NDC unit vertically; horizontally the caller multiplies by aspect if it wants
   * exact NDC). To make content follow a pointer drag, pass a negative dx for a rightward drag.
   */
  pan(dxNdc: number, dyNdc: number): void {
    if (!Number.isFinite(dxNdc) || !Number.isFinite(dyNdc)) return;
    const { right, up } = this.basis();
    const k = this.state.distance * Math.tan((this.state.fovY * DEG) / 2);
    const t = this.state.target;
    this.set({
      target: [
        t[0] + (right[0] * dxNdc + up[0] * dyNdc) * k,
        t[1] + (right[1] * dxNdc + up[1] * dyNdc) * k,
        t[2] + (right[2] * dxNdc + up[2] * dyNdc) * k,
      ],
    });
  }

  reset(): void {
    this.state = copyState(this.home);
  }

  /** Makes `state` (clamped) the new home and moves there (a new model's framing). */
  setHome(state: Partial<CameraState>): void {
    this.state = copyState(DEFAULT_CAMERA);
    this.set(state);
    this.home = copyState(this.state);
  }

  /** Unit vector from target to eye. */
  private offsetDir(): [number, number, number] {
    const y = this.state.yaw * DEG;
    const p = this.state.pitch * DEG;
    const cp = Math.cos(p);
    return [Math.sin(y) * cp, Math.sin(p), Math.cos(y) * cp];
  }

  /** Camera right and up vectors in world space. */
  basis(): { right: [number, number, number]; up: [number, number, number]; forward: [number, number, number] } {
    const y = this.state.yaw * DEG;
    const p = this.state.pitch * DEG;
    const sy = Math.sin(y), cy = Math.cos(y), sp = Math.sin(p), cp = Math.cos(p);
    return {
      right: [cy, 0, -sy],
      up: [-sy * sp, cp, -cy * sp],
      forward: [-sy * cp, -sp, -cy * cp],
    };
  }

  eye(out: vec3 = vec3.create()): vec3 {
    const d = this.offsetDir();
    const { distance, target } = this.state;
    out[0] = target[0] + d[0] * distance;
    out[1] = target[1] + d[1] * distance;
    out[2] = target[2] + d[2] * distance;
    return out;
  }

  view(out: mat4 = mat4.create()): mat4 {
    const e = this.eye();
    return mat4.lookAt(out, e, this.state.target, UP);
  }

  /** Sets the covered fractions of the viewport (clamped to [0, MAX_INSET]; non-finite → 0). */
  setInsets(insets: Partial<ViewInsets>): void {
    const f = (v: number | undefined): number => (typeof v === 'number' && Number.isFinite(v) ? clamp(v, 0, MAX_INSET) : 0);
    this.insets = { left: f(insets.left), right: f(insets.right), top: f(insets.top), bottom: f(insets.bottom) };
  }

  /**
   * Perspective projection whose centre (the view axis, through the target) lands in the middle
   * of the viewport's free part: the centred perspective followed by a shift in NDC, an off-axis
   * frustum like three.js's setViewOffset with an unchanged scale. The free part spans NDC x ∈
   * [−1 + 2·left, 1 − 2·right], so its centre is at x = left − right (y: bottom − top).
   */
  projection(aspect: number, out: mat4 = mat4.create()): mat4 {
    const a = Number.isFinite(aspect) && aspect > 0 ? aspect : 1;
    mat4.perspective(out, this.state.fovY * DEG, a, NEAR, FAR);
    const { left, right, top, bottom } = this.insets;
    const sx = left - right;
    const sy = bottom - top;
    const k = freeAreaScale(a, this.insets);
    // x_clip = k·x_clip + sx·w_clip (likewise y): scaled, then the row of w added to the rows of x and y.
    for (let col = 0; col < 4; col++) {
      out[col * 4] = k * out[col * 4] + sx * out[col * 4 + 3];
      out[col * 4 + 1] = k * out[col * 4 + 1] + sy * out[col * 4 + 3];
    }
    return out;
  }

  /** Field-wise comparison with tolerance; yaw is compared modulo 360. */
  equals(other: CameraState, eps = 1e-6): boolean {
    const s = this.state;
    const near = (a: number, b: number): boolean => Math.abs(a - b) <= eps;
    return (
      Math.abs(wrapDegrees(s.yaw - other.yaw)) <= eps &&
      near(s.pitch, other.pitch) &&
      near(s.distance, other.distance) &&
      near(s.fovY, other.fovY) &&
      near(s.target[0], other.target[0]) &&
      near(s.target[1], other.target[1]) &&
      near(s.target[2], other.target[2])
    );
  }
}
