import { describe, expect, it } from 'vitest';
import { runMaskJob } from '../../../src/masks/mask-job';
import type { MaskReply } from '../../../src/masks/protocol';
import { khronosBox, withRadius } from './meshes';

describe('runMaskJob (the worker body)', () => {
  it('posts progress, then done with every result buffer in the transfer list', () => {
    const posted: Array<{ reply: MaskReply; transfer?: ArrayBuffer[] }> = [];
    runMaskJob({ type: 'analyse', primitives: [withRadius(khronosBox(), 1)], options: {} }, (reply, transfer) => posted.push({ reply, transfer }));
    const last = posted[posted.length - 1];
    expect(posted.slice(0, -1).every((p) => p.reply.type === 'progress')).toBe(true);
    expect(last.reply.type).toBe('done');
    if (last.reply.type !== 'done') return;
    const r = last.reply.results[0];
    for (const a of [r.source, r.indices, r.vertexMasks, r.convexEdges, r.concaveEdges]) expect(last.transfer).toContain(a.buffer);
  });

  it('posts one error (and no done) when the analysis throws', () => {
    const posted: MaskReply[] = [];
    runMaskJob({ type: 'analyse', primitives: [{ positions: new Float32Array(9), indices: new Uint32Array([0, 1, 2]), radius: -1 }], options: {} }, (reply) => posted.push(reply));
    expect(posted).toEqual([{ type: 'error', message: expect.stringMatching(/radius/) }]);
  });
});
