import { describe, expect, it, vi } from 'vitest';
import { vec3 } from 'gl-matrix';
import { DEFAULT_CAMERA, OrbitCamera } from '../../../src/scene/camera';
import {
  applyAction,
  dragModeFor,
  dragToAction,
  keyToAction,
  OrbitControls,
  pinchToActions,
  wheelToZoomFactor,
  ORBIT_ARIA_LABEL,
} from '../../../src/scene/orbit';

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
