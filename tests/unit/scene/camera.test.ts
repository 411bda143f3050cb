import { describe, expect, it } from 'vitest';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { DEFAULT_CAMERA, FAR, freeAreaScale, MAX_INSET, NEAR, OrbitCamera, wrapDegrees } from '../../../src/scene/camera';

const close = (a: ArrayLike<number>, b: ArrayLike<number>, eps = 1e-6): void => {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) expect(Math.abs(a[i] - b[i]), `index ${i}: ${a[i]} vs ${b[i]}`).toBeLessThanOrEqual(eps);
};

describe('OrbitCamera', () => {
  it('default view is a translation by (0,0,-3.2)', () => {
    const cam = new OrbitCamera();
    const expected = mat4.fromTranslation(mat4.create(), [0, 0, -3.2]);
    close(cam.view(), expected, 1e-6);
    close(cam.eye(), [0, 0, 3.2]);
    expect(cam.state).toEqual({ yaw: 0, pitch: 0, distance: 3.2, target: [0, 0, 0], fovY: 45 });
  });

  it('does not alias DEFAULT_CAMERA or the constructor target', () => {
    const t: [number, number, number] = [1, 2, 3];
    const cam = new OrbitCamera({ target: t });
    t[0] = 99;
    expect(cam.state.target).toEqual([1, 2, 3]);
    const c2 = new OrbitCamera();
    c2.pan(1, 1);
    expect(DEFAULT_CAMERA.target).toEqual([0, 0, 0]);
  });

  it('yaw 90 puts the eye at +X, yaw -90 at -X, pitch raises the eye', () => {
    const cam = new OrbitCamera({ yaw: 90 });
    close(cam.eye(), [3.2, 0, 0]);
    cam.set({ yaw: -90 });
    close(cam.eye(), [-3.2, 0, 0]);
    cam.set({ yaw: 0, pitch: 30 });
    const e = cam.eye();
    // eye() defaults to a Float32Array (gl-matrix), hence float32 tolerances
    expect(e[1]).toBeCloseTo(3.2 * Math.sin(Math.PI / 6), 6);
    expect(e[2]).toBeCloseTo(3.2 * Math.cos(Math.PI / 6), 6);
  });

  it('view maps the target to (0,0,-distance) in view space for any orientation', () => {
    const cam = new OrbitCamera({ yaw: 37, pitch: -20, distance: 5, target: [0.3, -0.2, 0.1] });
    const v = cam.view();
    const p = vec3.transformMat4(vec3.create(), cam.state.target, v);
    close(p, [0, 0, -5], 1e-5);
    const e = vec3.transformMat4(vec3.create(), cam.eye(), v);
    close(e, [0, 0, 0], 1e-5);
  });

  it('clamps pitch at ±89 without flipping', () => {
    const cam = new OrbitCamera();
    cam.rotate(0, 500);
    expect(cam.state.pitch).toBe(89);
    const e = cam.eye();
    expect(e[1]).toBeGreaterThan(0);
    expect(e[2]).toBeGreaterThan(0); // still on the +Z side: no flip over the pole
    cam.rotate(0, -1000);
    expect(cam.state.pitch).toBe(-89);
    expect(cam.eye()[2]).toBeGreaterThan(0);
    // The view matrix stays finite and up stays +Y-ish.
    const v = cam.view();
    for (const x of v) expect(Number.isFinite(x)).toBe(true);
    expect(v[5]).toBeGreaterThan(0);
  });

  it('wraps yaw to (-180, 180]', () => {
    expect(wrapDegrees(180)).toBe(180);
    expect(wrapDegrees(-180)).toBe(180);
    expect(wrapDegrees(190)).toBe(-170);
    expect(wrapDegrees(-190)).toBe(170);
    expect(wrapDegrees(720 + 45)).toBe(45);
    expect(Object.is(wrapDegrees(360), 0)).toBe(true);
    const cam = new OrbitCamera({ yaw: 170 });
    cam.rotate(20, 0);
    expect(cam.state.yaw).toBeCloseTo(-170, 9);
  });

  it('zoom multiplies and clamps the distance', () => {
    const cam = new OrbitCamera();
    cam.zoom(0.5);
    expect(cam.state.distance).toBeCloseTo(1.6, 12);
    cam.zoom(0.001);
    expect(cam.state.distance).toBe(0.3);
    cam.zoom(1e6);
    expect(cam.state.distance).toBe(20);
    cam.zoom(0);
    cam.zoom(-2);
    cam.zoom(Number.NaN);
    expect(cam.state.distance).toBe(20);
    cam.set({ distance: 0 });
    expect(cam.state.distance).toBe(0.3);
  });

  it('pan moves the target perpendicular to the view direction, scaled by distance·tan(fov/2)', () => {
    for (const [yaw, pitch] of [[0, 0], [90, 0], [33, 41], [-120, -70]]) {
      const cam = new OrbitCamera({ yaw, pitch });
      const eye0 = cam.eye();
      const dir = vec3.normalize(vec3.create(), vec3.sub(vec3.create(), cam.state.target, eye0));
      cam.pan(0.5, -0.25);
      const t = cam.state.target;
      expect(Math.abs(vec3.dot(t, dir))).toBeLessThan(1e-6);
      const k = 3.2 * Math.tan((45 * Math.PI) / 180 / 2);
      expect(vec3.length(t)).toBeCloseTo(k * Math.hypot(0.5, 0.25), 9);
      // Orientation and distance are unchanged: the eye moved by the same amount.
      const eye1 = cam.eye();
      close(vec3.sub(vec3.create(), eye1, eye0), t, 1e-6);
    }
    // Positive dx moves the target along screen right (+X at yaw 0), dy along screen up.
    const cam = new OrbitCamera();
    cam.pan(1, 0);
    expect(cam.state.target[0]).toBeGreaterThan(0);
    cam.reset();
    cam.pan(0, 1);
    expect(cam.state.target[1]).toBeGreaterThan(0);
    // In view space the target moved by exactly (dx·k, dy·k) relative to the old view.
    const c2 = new OrbitCamera({ yaw: 25, pitch: 10 });
    const v0 = c2.view();
    c2.pan(0.3, 0.2);
    const p = vec3.transformMat4(vec3.create(), c2.state.target, v0);
    const k = 3.2 * Math.tan((45 * Math.PI) / 360);
    close(p, [0.3 * k, 0.2 * k, -3.2], 1e-6);
  });

  it('reset returns to the constructor state (DEFAULT_CAMERA when none given)', () => {
    const cam = new OrbitCamera();
    cam.rotate(40, 20);
    cam.zoom(2);
    cam.pan(0.4, 0.1);
    cam.set({ fovY: 60 });
    cam.reset();
    expect(cam.equals(DEFAULT_CAMERA)).toBe(true);
    expect(cam.state).toEqual(DEFAULT_CAMERA);
    const custom = new OrbitCamera({ yaw: 30, distance: 5 });
    custom.rotate(10, 10);
    custom.reset();
    expect(custom.state).toEqual({ ...DEFAULT_CAMERA, target: [0, 0, 0], yaw: 30, distance: 5 });
    // reset does not share the home object
    custom.pan(1, 0);
    expect(custom.home.target).toEqual([0, 0, 0]);
  });

  it('projection matches gl-matrix perspective with fov 45°, near 0.1, far 100', () => {
    const cam = new OrbitCamera();
    const expected = mat4.perspective(mat4.create(), Math.PI / 4, 16 / 9, 0.1, 100);
    close(cam.projection(16 / 9), expected, 1e-7);
    expect(NEAR).toBe(0.1);
    expect(FAR).toBe(100);
    const out = mat4.create();
    expect(cam.projection(1, out)).toBe(out);
  });

  it('equals compares with tolerance and yaw modulo 360', () => {
    const cam = new OrbitCamera({ yaw: 180 });
    expect(cam.equals({ ...DEFAULT_CAMERA, yaw: -180 })).toBe(true);
    expect(cam.equals({ ...DEFAULT_CAMERA, yaw: 180 + 1e-9 })).toBe(true);
    expect(cam.equals({ ...DEFAULT_CAMERA, yaw: 179 })).toBe(false);
    expect(cam.equals({ ...DEFAULT_CAMERA, yaw: 179 }, 2)).toBe(true);
    expect(cam.equals({ ...DEFAULT_CAMERA, yaw: 180, target: [0, 0, 1e-3] })).toBe(false);
    expect(cam.equals({ ...DEFAULT_CAMERA, yaw: 180, distance: 3.3 })).toBe(false);
    expect(cam.equals({ ...DEFAULT_CAMERA, yaw: 180, fovY: 50 })).toBe(false);
  });

  it('set ignores non-finite values', () => {
    const cam = new OrbitCamera();
    cam.set({ yaw: Number.NaN, pitch: Infinity, distance: Number.NaN, target: [Number.NaN, 0, 0] });
    expect(cam.state).toEqual(DEFAULT_CAMERA);
  });
});

/** Pixel position (x right, y down) of world point `p` on a `w`×`h` viewport. */
function toPixels(cam: OrbitCamera, p: [number, number, number], w: number, h: number): [number, number] {
  const vp = mat4.multiply(mat4.create(), cam.projection(w / h), cam.view());
  const c = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], vp);
  return [((c[0] / c[3] + 1) / 2) * w, ((1 - c[1] / c[3]) / 2) * h];
}

describe('OrbitCamera view insets (off-centre projection)', () => {
  it('puts the target in the middle of the free part of the viewport', () => {
    const w = 1100, h = 640, panel = 308; // the desktop panel: 300 px wide, 8 px from the edge
    const cam = new OrbitCamera({ yaw: 30, pitch: 20, target: [0.2, -0.1, 0.3] });
    cam.setInsets({ right: panel / w });
    const [x, y] = toPixels(cam, cam.state.target, w, h);
    expect(x).toBeCloseTo((w - panel) / 2, 3);
    expect(y).toBeCloseTo(h / 2, 3);
    cam.setInsets({ left: 0.1, top: 0.2 });
    const [x2, y2] = toPixels(cam, cam.state.target, w, h);
    expect(x2).toBeCloseTo(0.1 * w + (0.9 * w) / 2, 3);
    expect(y2).toBeCloseTo(0.2 * h + (0.8 * h) / 2, 3);
  });

  it('only shifts the picture: every point moves by the same pixels, so sizes and depth stay', () => {
    const w = 900, h = 600;
    const centred = new OrbitCamera({ yaw: -40, pitch: 10 });
    const shifted = new OrbitCamera({ yaw: -40, pitch: 10 });
    shifted.setInsets({ right: 0.3 });
    for (const p of [[0, 0, 0], [1, 0, 0], [0, 1, 0], [-0.7, 0.4, 0.9], [0.5, -0.8, -0.6]] as [number, number, number][]) {
      const a = toPixels(centred, p, w, h);
      const b = toPixels(shifted, p, w, h);
      expect(b[0] - a[0], `${p}`).toBeCloseTo(-0.3 * w / 2, 3);
      expect(b[1] - a[1], `${p}`).toBeCloseTo(0, 3);
    }
    // Depth (z and w rows) is untouched.
    const pa = centred.projection(w / h), pb = shifted.projection(w / h);
    for (const i of [2, 3, 6, 7, 10, 11, 14, 15]) expect(pb[i]).toBe(pa[i]);
  });

  it('no insets is exactly the centred perspective; insets are clamped and not part of the pose', () => {
    const cam = new OrbitCamera();
    const centred = mat4.perspective(mat4.create(), Math.PI / 4, 4 / 3, NEAR, FAR);
    cam.setInsets({ right: 0.2 });
    cam.setInsets({});
    expect(Array.from(cam.projection(4 / 3))).toEqual(Array.from(centred));
    cam.setInsets({ right: 5, left: -1, top: Number.NaN });
    expect(cam.insets).toEqual({ left: 0, right: MAX_INSET, top: 0, bottom: 0 });
    expect(cam.equals(DEFAULT_CAMERA)).toBe(true);
    cam.reset();
    expect(cam.insets.right).toBe(MAX_INSET);
  });

  it('zooms out when the free part is shorter than the viewport: what filled the height fits the free part', () => {
    const w = 960, h = 600;
    const insets = { left: 0, right: 0.32, top: 0.18, bottom: 0 };
    expect(freeAreaScale(w / h, insets)).toBeCloseTo(0.82, 6); // the free height is the shorter side
    expect(freeAreaScale(1280 / 720, { left: 0, right: 0.24, top: 0.1, bottom: 0 })).toBeCloseTo(0.9, 6);
    expect(freeAreaScale(1100 / 640, { left: 0, right: 0.28, top: 0, bottom: 0 })).toBe(1); // a wide desktop keeps its framing
    const centred = new OrbitCamera({ yaw: 10, pitch: 15 });
    const framed = new OrbitCamera({ yaw: 10, pitch: 15 });
    framed.setInsets(insets);
    const c = toPixels(framed, framed.state.target, w, h);
    for (const p of [[0.6, 0, 0], [0, 0.7, 0], [-0.3, 0.2, 0.5]] as [number, number, number][]) {
      const a = toPixels(centred, p, w, h), a0 = toPixels(centred, centred.state.target, w, h);
      const b = toPixels(framed, p, w, h);
      expect(b[0] - c[0], `${p}`).toBeCloseTo(0.82 * (a[0] - a0[0]), 3);
      expect(b[1] - c[1], `${p}`).toBeCloseTo(0.82 * (a[1] - a0[1]), 3);
    }
  });
});
