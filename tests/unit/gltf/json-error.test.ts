// The JSON syntax-error locator.

import { describe, expect, it } from 'vitest';
import { findJsonSyntaxError } from '../../../src/gltf/json-error';

describe('findJsonSyntaxError', () => {
  it('finds the line and column of a JSON syntax error', () => {
    const err = findJsonSyntaxError('{\n  "asset": {\n    "version": "2.0",\n  }\n}');
    expect(err.line).toBe(4);
    expect(err.column).toBe(3);
    expect(findJsonSyntaxError('{"a": [1, 2').reason).toMatch(/end of file/);
  });
});
