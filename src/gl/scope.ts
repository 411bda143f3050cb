// Ownership of GL objects: each model (and the renderer's shared objects) lives in a scope,
// freed in one call when it is replaced. dispose() is idempotent.

export interface Disposable {
  dispose(): void;
}

export class ResourceScope implements Disposable {
  private items: Disposable[] = [];

  add<T extends Disposable>(item: T): T {
    this.items.push(item);
    return item;
  }

  /** Wraps a raw GL handle with its delete call. */
  own<T>(handle: T, release: (h: T) => void): T {
    this.items.push({ dispose: () => release(handle) });
    return handle;
  }

  dispose(): void {
    const items = this.items;
    this.items = [];
    for (let i = items.length - 1; i >= 0; i--) items[i].dispose();
  }
}
