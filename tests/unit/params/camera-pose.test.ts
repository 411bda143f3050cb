import { describe, expect, it } from 'vitest';
import { POSE_LIMITS, checkCameraPose, decodeCamera, encodeCamera } from '../../../src/params/camera-pose';
import { MAX_DISTANCE, MIN_DISTANCE, PITCH_LIMIT, TARGET_LIMIT } from '../../../src/scene/camera';

const pose = { yaw: 10, pitch: -20, distance: 4, target: [0.1, 0.2, 0.3] };

describe('camera pose check', () => {
  it('takes its limits from the camera', () => {
    expect(POSE_LIMITS.pitch).toEqual([-PITCH_LIMIT, PITCH_LIMIT]);
    expect(POSE_LIMITS.distance).toEqual([MIN_DISTANCE, MAX_DISTANCE]);
    expect(POSE_LIMITS.target).toEqual([-TARGET_LIMIT, TARGET_LIMIT]);
  });

  it('accepts a pose in range unchanged, in both modes', () => {
    for (const mode of ['strict', 'clamp'] as const) {
      expect(checkCameraPose(pose, mode), mode).toEqual({ ok: true, camera: pose, clamped: [] });
      expect(checkCameraPose({ ...pose, fovY: 30 }, mode), mode).toEqual({ ok: true, camera: { ...pose, fovY: 30 }, clamped: [] });
    }
  });

  it('strict: out of range is an error naming the field and its range', () => {
    const err = (input: unknown) => {
      const c = checkCameraPose(input, 'strict');
      return c.ok ? null : c.error;
    };
    expect(err({ ...pose, pitch: 120 })).toMatch(/pitch is out of range: it must be between -89 and 89/);
    expect(err({ ...pose, distance: 0 })).toMatch(/distance is out of range/);
    expect(err({ ...pose, fovY: 0 })).toMatch(/fovY is out of range/);
    expect(err({ ...pose, target: [0, 0, 1001] })).toMatch(/target must be three numbers between -1000 and 1000/);
    expect(err({ ...pose, yaw: 1e7 })).toMatch(/yaw is out of range/);
  });

  it('clamp: out of range is clamped and the moved fields are named; yaw wraps silently', () => {
    const c = checkCameraPose({ yaw: 370, pitch: 300, distance: 100, target: [-5000, 0, 0], fovY: 500 }, 'clamp');
    expect(c).toEqual({
      ok: true,
      camera: { yaw: 10, pitch: PITCH_LIMIT, distance: MAX_DISTANCE, target: [-TARGET_LIMIT, 0, 0], fovY: 179 },
      clamped: ['pitch', 'distance', 'fovY', 'target'],
    });
  });

  it('both modes refuse wrong shapes: unknown keys, strings, missing fields, bad targets', () => {
    const bad: unknown[] = [
      null, 'home', [1, 2], { ...pose, eval: 'x' }, { ...pose, yaw: '1' }, { ...pose, distance: NaN }, { pitch: 0, distance: 3, target: [0, 0, 0] },
      { ...pose, target: [0, 0] }, { ...pose, target: [0, 0, Infinity] }, { ...pose, target: 'origin' },
    ];
    for (const mode of ['strict', 'clamp'] as const) {
      for (const input of bad) expect(checkCameraPose(input, mode).ok, `${mode} ${JSON.stringify(input)}`).toBe(false);
    }
    const c = checkCameraPose({ ...pose, zoom: 2 }, 'clamp');
    expect(!c.ok && c.error).toMatch(/unknown camera key "zoom"/);
  });

  it('partial poses (postMessage) take any subset', () => {
    expect(checkCameraPose({ yaw: 400 }, 'strict', { partial: true })).toEqual({ ok: true, camera: { yaw: 400 }, clamped: [] });
    expect(checkCameraPose({}, 'strict', { partial: true })).toEqual({ ok: true, camera: {}, clamped: [] });
    expect(checkCameraPose({ yaw: 1 }, 'strict').ok).toBe(false);
  });
});

describe('cam= codec', () => {
  it('round-trips to 1e-4 and writes fovY only when not 45°', () => {
    expect(encodeCamera({ yaw: -33.123456, pitch: 12.5, distance: 2.75, target: [0.1, -0.2, 0.3] })).toBe('-33.1235,12.5,2.75,0.1,-0.2,0.3');
    expect(encodeCamera({ yaw: -0.00001, pitch: 0, distance: 3, target: [0, 0, 0] })).toBe('0,0,3,0,0,0');
    expect(encodeCamera({ yaw: 0, pitch: 0, distance: 3, target: [0, 0, 0], fovY: 45 })).toBe('0,0,3,0,0,0');
    expect(decodeCamera('0,0,3,0,0,0,30')).toEqual({ ok: true, camera: { yaw: 0, pitch: 0, distance: 3, target: [0, 0, 0], fovY: 30 }, clamped: [] });
  });

  it('clamps out-of-range values (a link still opens) and refuses malformed text', () => {
    expect(decodeCamera('1,2,3').ok).toBe(false);
    expect(decodeCamera('a,0,3,0,0,0').ok).toBe(false);
    expect(decodeCamera('0,200,0.01,0,0,0')).toEqual({ ok: true, camera: { yaw: 0, pitch: 89, distance: 0.3, target: [0, 0, 0] }, clamped: ['pitch', 'distance'] });
  });
});
