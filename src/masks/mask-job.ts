/** One mask request, start to finish: the body of the worker, and of the in-line fallback where there is no Worker. */
import { analyseMesh, type MaskGeometry } from './mesh-analysis';
import { resultTransferables, type MaskRequest, type PostReply } from './protocol';

export function runMaskJob(request: MaskRequest, post: PostReply): void {
  try {
    const { primitives, options } = request;
    // progress in proportion to triangle counts, which is what the time goes with
    const weights = primitives.map((p) => Math.max(1, p.indices.length / 3));
    const total = weights.reduce((a, b) => a + b, 0);
    const results: MaskGeometry[] = [];
    let done = 0;
    primitives.forEach((primitive, p) => {
      const label = primitives.length > 1 ? `masks: primitive ${p + 1}/${primitives.length}` : 'masks';
      results.push(
        analyseMesh(primitive, options, (fraction, stage) => post({ type: 'progress', fraction: (done + fraction * weights[p]) / total, label: `${label}, ${stage}` })),
      );
      done += weights[p];
    });
    post({ type: 'done', results }, resultTransferables(results));
  } catch (error) {
    post({ type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
}
