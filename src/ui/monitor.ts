// fps / frame-time monitor. It only listens to frames the app draws anyway (App's onFrame), so it
// never causes a frame itself: an idle scene shows "idle" and costs nothing. Updates the text at
// most four times a second, and once more, a second after the last frame, to say "idle".

export class FrameMonitor {
  private times: number[] = [];
  private lastCpu = 0;
  private frames = 0;
  private lastPaint = 0;
  private idleTimer = 0;

  constructor(private el: HTMLElement) {
    this.el.textContent = 'idle · 0 frames';
    this.el.title = 'Frames are drawn only when something changes or moves; CPU time is what drawing one frame took on the main thread';
  }

  /** One frame was drawn, taking `cpuMs` on the CPU. */
  frame(cpuMs: number): void {
    const now = performance.now();
    this.frames++;
    this.lastCpu = cpuMs;
    this.times.push(now);
    while (this.times.length && now - this.times[0] > 1000) this.times.shift();
    if (now - this.lastPaint > 250) this.paint(now);
    clearTimeout(this.idleTimer);
    this.idleTimer = window.setTimeout(() => this.paint(performance.now()), 1100);
  }

  private paint(now: number): void {
    this.lastPaint = now;
    while (this.times.length && now - this.times[0] > 1000) this.times.shift();
    const cpu = `CPU ${this.lastCpu.toFixed(1)} ms`;
    // A few frames after a change are "on demand"; a steady stream (animation, dragging) has a rate.
    if (this.times.length < 5) {
      this.el.textContent = `${this.times.length ? 'on demand' : 'idle'} · ${this.frames} frames · ${cpu}`;
      return;
    }
    const span = (this.times[this.times.length - 1] - this.times[0]) / 1000;
    const fps = span > 0 ? (this.times.length - 1) / span : 0;
    this.el.textContent = `${fps.toFixed(0)} fps · ${fps > 0 ? (1000 / fps).toFixed(1) : '–'} ms · ${cpu}`;
  }

  dispose(): void {
    clearTimeout(this.idleTimer);
  }
}
