import { describe, expect, it, vi } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { DEFAULT_CAMERA, FAR, NEAR, OrbitCamera, wrapDegrees } from '../../src/scene/camera';
import {
  applyAction,
  dragModeFor,
  dragToAction,
  keyToAction,
  OrbitControls,
  pinchToActions,
  wheelToZoomFactor,
  ORBIT_ARIA_LABEL,
} from '../../src/scene/orbit';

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

describe('keyToAction', () => {
  const k = (key: string, shiftKey = false, extra: { ctrlKey?: boolean; altKey?: boolean; metaKey?: boolean } = {}) =>
    keyToAction({ key, shiftKey, ...extra });

  it('arrows rotate 5°, shift+arrows pan', () => {
    expect(k('ArrowLeft')).toEqual({ kind: 'rotate', dYaw: 5, dPitch: 0 });
    expect(k('ArrowRight')).toEqual({ kind: 'rotate', dYaw: -5, dPitch: 0 });
    expect(k('ArrowUp')).toEqual({ kind: 'rotate', dYaw: 0, dPitch: -5 });
    expect(k('ArrowDown')).toEqual({ kind: 'rotate', dYaw: 0, dPitch: 5 });
    for (const key of ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown']) expect(k(key, true)?.kind).toBe('pan');
    // shift+arrow matches a pan drag in the same direction
    expect(k('ArrowRight', true)).toEqual({ kind: 'pan', dx: -0.1, dy: 0 });
    const drag = dragToAction('pan', 10, 0, 200);
    expect(drag.kind === 'pan' && drag.dx < 0).toBe(true);
  });

  it('zoom keys', () => {
    for (const key of ['+', '=', 'PageUp']) {
      const a = k(key);
      expect(a?.kind).toBe('zoom');
      expect(a && a.kind === 'zoom' && a.factor < 1).toBe(true);
    }
    for (const key of ['-', 'PageDown']) {
      const a = k(key);
      expect(a && a.kind === 'zoom' && a.factor > 1).toBe(true);
    }
    expect(k('+', true)?.kind).toBe('zoom'); // '+' needs shift on many layouts
  });

  it('reset keys and unhandled keys', () => {
    expect(k('0')).toEqual({ kind: 'reset' });
    expect(k('Home')).toEqual({ kind: 'reset' });
    for (const key of ['a', 'Enter', ' ', 'Tab', 'Escape', 'End', '1']) expect(k(key)).toBeNull();
    // Browser shortcuts are left alone
    expect(k('0', false, { ctrlKey: true })).toBeNull();
    expect(k('+', false, { metaKey: true })).toBeNull();
    expect(k('ArrowLeft', false, { altKey: true })).toBeNull();
  });
});

describe('pointer/wheel mapping', () => {
  it('drag mode', () => {
    expect(dragModeFor({ button: 0, shiftKey: false })).toBe('rotate');
    expect(dragModeFor({ button: 0, shiftKey: true })).toBe('pan');
    expect(dragModeFor({ button: 2, shiftKey: false })).toBe('pan');
    expect(dragModeFor({ button: 1, shiftKey: false })).toBe('pan');
  });

  it('rotate drag is 0.4°/px by default, direction matches arrow keys', () => {
    expect(dragToAction('rotate', 10, -5, 100)).toEqual({ kind: 'rotate', dYaw: -4, dPitch: -2 });
    expect(dragToAction('rotate', 10, 0, 100, 1)).toEqual({ kind: 'rotate', dYaw: -10, dPitch: 0 });
  });

  it('pan drag keeps the point under the pointer (2/h units per px)', () => {
    const cam = new OrbitCamera();
    const h = 400;
    const v0 = cam.view();
    applyAction(cam, dragToAction('pan', 40, 0, h));
    // Content moves right by 40px → target moves left by 40 px worth of world units.
    const k = 3.2 * Math.tan(Math.PI / 8);
    expect(cam.state.target[0]).toBeCloseTo((-2 * 40 * k) / h, 9);
    const p = vec3.transformMat4(vec3.create(), [0, 0, 0], cam.view());
    const p0 = vec3.transformMat4(vec3.create(), [0, 0, 0], v0);
    expect(p[0] - p0[0]).toBeCloseTo((2 * 40 * k) / h, 6);
  });

  it('wheel factor: down zooms out, up zooms in, line/page modes scale', () => {
    expect(wheelToZoomFactor(100)).toBeGreaterThan(1);
    expect(wheelToZoomFactor(-100)).toBeLessThan(1);
    expect(wheelToZoomFactor(0)).toBe(1);
    expect(wheelToZoomFactor(3, 1)).toBeCloseTo(wheelToZoomFactor(48, 0), 12);
    expect(wheelToZoomFactor(1e9)).toBeLessThan(2);
    expect(wheelToZoomFactor(Number.NaN)).toBe(1);
  });

  it('pinch: spreading zooms in, moving the midpoint pans, zoom flag respected', () => {
    const a0 = { x: 100, y: 100 }, b0 = { x: 200, y: 100 };
    const spread = pinchToActions(a0, b0, { x: 50, y: 100 }, { x: 250, y: 100 }, 300, true);
    expect(spread).toEqual([{ kind: 'zoom', factor: 0.5 }]);
    expect(pinchToActions(a0, b0, { x: 50, y: 100 }, { x: 250, y: 100 }, 300, false)).toEqual([]);
    const moved = pinchToActions(a0, b0, { x: 110, y: 100 }, { x: 210, y: 100 }, 300, true);
    expect(moved).toHaveLength(1);
    expect(moved[0].kind).toBe('pan');
  });

  it('applyAction reports whether the camera changed', () => {
    const cam = new OrbitCamera({ pitch: 89 });
    expect(applyAction(cam, { kind: 'rotate', dYaw: 0, dPitch: 5 })).toBe(false);
    expect(applyAction(cam, { kind: 'rotate', dYaw: 5, dPitch: 0 })).toBe(true);
    expect(applyAction(cam, { kind: 'reset' })).toBe(true);
    expect(applyAction(cam, { kind: 'reset' })).toBe(false);
  });
});

// Minimal element stand-in for exercising OrbitControls under node (no DOM).
class FakeElement extends EventTarget {
  style: Record<string, string> = { touchAction: '' };
  clientHeight = 400;
  private attrs = new Map<string, string>();
  captured = new Set<number>();
  added: string[] = [];
  removed: string[] = [];
  focused = 0;
  get tabIndex(): number { return Number(this.attrs.get('tabindex') ?? -1); }
  set tabIndex(v: number) { this.attrs.set('tabindex', String(v)); }
  hasAttribute(n: string): boolean { return this.attrs.has(n); }
  getAttribute(n: string): string | null { return this.attrs.get(n) ?? null; }
  setAttribute(n: string, v: string): void { this.attrs.set(n, v); }
  removeAttribute(n: string): void { this.attrs.delete(n); }
  setPointerCapture(id: number): void { this.captured.add(id); }
  releasePointerCapture(id: number): void { this.captured.delete(id); }
  hasPointerCapture(id: number): boolean { return this.captured.has(id); }
  focus(): void { this.focused++; }
  override addEventListener(type: string, fn: EventListenerOrEventListenerObject | null, o?: AddEventListenerOptions | boolean): void {
    this.added.push(type);
    super.addEventListener(type, fn, o);
  }
  override removeEventListener(type: string, fn: EventListenerOrEventListenerObject | null, o?: EventListenerOptions | boolean): void {
    this.removed.push(type);
    super.removeEventListener(type, fn, o);
  }
}

function ev<T extends object>(type: string, props: T): Event & T {
  const e = new Event(type, { cancelable: true });
  return Object.assign(e, props);
}
const ptr = (type: string, id: number, x: number, y: number, extra: object = {}) =>
  ev(type, { pointerId: id, clientX: x, clientY: y, button: 0, shiftKey: false, pointerType: 'touch', ...extra });

describe('OrbitControls (fake element)', () => {
  function setup(zoom = true) {
    const el = new FakeElement();
    const cam = new OrbitCamera();
    const onChange = vi.fn();
    const ctl = new OrbitControls(el as unknown as HTMLElement, cam, { zoom, onChange });
    return { el, cam, onChange, ctl };
  }

  it('sets touch-action, tabindex and aria-label, restores them on dispose', () => {
    const { el, ctl } = setup();
    expect(el.style.touchAction).toBe('none');
    expect(el.getAttribute('tabindex')).toBe('0');
    expect(el.getAttribute('aria-label')).toBe(ORBIT_ARIA_LABEL);
    ctl.dispose();
    expect(el.style.touchAction).toBe('');
    expect(el.hasAttribute('tabindex')).toBe(false);
    expect(el.hasAttribute('aria-label')).toBe(false);
    expect([...el.removed].sort()).toEqual([...el.added].sort());
  });

  it('drag rotates with pointer capture and calls onChange; dispose stops it', () => {
    const { el, cam, onChange, ctl } = setup();
    el.dispatchEvent(ptr('pointerdown', 1, 100, 100, { pointerType: 'mouse' }));
    expect(el.captured.has(1)).toBe(true);
    el.dispatchEvent(ptr('pointermove', 1, 110, 100));
    expect(cam.state.yaw).toBeCloseTo(-4, 9);
    expect(onChange).toHaveBeenCalledTimes(1);
    el.dispatchEvent(ptr('pointerup', 1, 110, 100));
    expect(el.captured.size).toBe(0);
    el.dispatchEvent(ptr('pointermove', 1, 150, 100));
    expect(onChange).toHaveBeenCalledTimes(1);
    ctl.dispose();
    el.dispatchEvent(ev('keydown', { key: 'ArrowLeft', shiftKey: false }));
    el.dispatchEvent(ev('dblclick', {}));
    expect(onChange).toHaveBeenCalledTimes(1);
  });

  it('two pointers pinch-zoom', () => {
    const { el, cam, onChange } = setup();
    el.dispatchEvent(ptr('pointerdown', 1, 100, 100));
    el.dispatchEvent(ptr('pointerdown', 2, 200, 100));
    el.dispatchEvent(ptr('pointermove', 2, 300, 100)); // spread 100 → 200, midpoint moves too
    expect(cam.state.distance).toBeCloseTo(1.6, 9);
    expect(cam.state.yaw).toBe(0);
    expect(onChange).toHaveBeenCalledTimes(1);
  });

  it('wheel zooms with preventDefault only when enabled', () => {
    const { el, cam, ctl } = setup(false);
    const w1 = ev('wheel', { deltaY: 100, deltaMode: 0 });
    el.dispatchEvent(w1);
    expect(w1.defaultPrevented).toBe(false);
    expect(cam.state.distance).toBe(3.2);
    ctl.setZoomEnabled(true);
    const w2 = ev('wheel', { deltaY: 100, deltaMode: 0 });
    el.dispatchEvent(w2);
    expect(w2.defaultPrevented).toBe(true);
    expect(cam.state.distance).toBeGreaterThan(3.2);
  });

  it('keyboard: preventDefault only for handled keys; dblclick resets', () => {
    const { el, cam, onChange } = setup();
    const a = ev('keydown', { key: 'ArrowLeft', shiftKey: false });
    el.dispatchEvent(a);
    expect(a.defaultPrevented).toBe(true);
    expect(cam.state.yaw).toBe(5);
    const b = ev('keydown', { key: 'Tab', shiftKey: false });
    el.dispatchEvent(b);
    expect(b.defaultPrevented).toBe(false);
    el.dispatchEvent(ev('dblclick', {}));
    expect(cam.equals(DEFAULT_CAMERA)).toBe(true);
    expect(onChange).toHaveBeenCalledTimes(2);
  });
});
