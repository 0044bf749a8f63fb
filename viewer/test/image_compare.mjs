// Two screenshots compared as a person would: over 8 × 8 pixel blocks (so antialiasing and
// single-pixel shifts of lines do not count), the mean colour difference must be small and only
// a few blocks may differ clearly.
import { PNG } from 'pngjs';

const BLOCK = 8;

function blocks(png) {
  const w = Math.floor(png.width / BLOCK), h = Math.floor(png.height / BLOCK), out = new Float64Array(w * h * 3);
  for (let y = 0; y < h * BLOCK; ++y)
    for (let x = 0; x < w * BLOCK; ++x)
      for (let c = 0; c < 3; ++c) out[(Math.floor(y / BLOCK) * w + Math.floor(x / BLOCK)) * 3 + c] += png.data[(y * png.width + x) * 4 + c] / (BLOCK * BLOCK);
  return out;
}

export function compareImages(expectedBytes, actualBytes, { meanLimit = 2.0, blockLimit = 24, blockShare = 0.01 } = {}) {
  const a = PNG.sync.read(expectedBytes), b = PNG.sync.read(actualBytes);
  if (a.width !== b.width || a.height !== b.height)
    return { ok: false, why: `size ${b.width} × ${b.height}, expected ${a.width} × ${a.height}` };
  const x = blocks(a), y = blocks(b);
  let total = 0, differing = 0;
  for (let k = 0; k < x.length; k += 3) {
    const d = (Math.abs(x[k] - y[k]) + Math.abs(x[k + 1] - y[k + 1]) + Math.abs(x[k + 2] - y[k + 2])) / 3;
    total += d;
    if (d > blockLimit) ++differing;
  }
  const mean = total / (x.length / 3), share = differing / (x.length / 3);
  const ok = mean <= meanLimit && share <= blockShare;
  return { ok, why: `mean block difference ${mean.toFixed(2)} of 255 (limit ${meanLimit}), ${(100 * share).toFixed(2)} % of blocks off by more than ${blockLimit} (limit ${100 * blockShare} %)` };
}
