// The density φ as the page colours it: the same formulas as the C++ library (thesis eq. 2.9 on
// the plane, eq. 5.8 on the sphere), evaluated where the picture needs them.

// φ(x, y) = w0 + Σ w exp(−½ dᵀ Σ⁻¹ d); a Gaussian is [mx, my, sxx, sxy, syy, w].
export function planeDensity(density) {
  const terms = density.gaussians.map(([mx, my, a, b, c, w]) => {
    const det = a * c - b * b;
    return { mx, my, pa: c / det, pb: -b / det, pc: a / det, w };
  });
  return (x, y) => {
    let v = density.uniform;
    for (const g of terms) {
      const dx = x - g.mx, dy = y - g.my;
      v += g.w * Math.exp(-0.5 * (g.pa * dx * dx + 2 * g.pb * dx * dy + g.pc * dy * dy));
    }
    return v;
  };
}

// φ(q) = w0 + Σ w exp(−d² / 2σ²), d the geodesic distance from the unit direction q to the mean;
// a Gaussian is [mx, my, mz, σ (rad), w].
export function sphereDensity(density) {
  return (x, y, z) => {
    let v = density.uniform;
    for (const [mx, my, mz, sigma, w] of density.gaussians) {
      const cx = y * mz - z * my, cy = z * mx - x * mz, cz = x * my - y * mx;
      const d = Math.atan2(Math.hypot(cx, cy, cz), x * mx + y * my + z * mz);
      v += w * Math.exp((-0.5 * d * d) / (sigma * sigma));
    }
    return v;
  };
}

// A light sequential ramp (white, yellow, orange, red) for s in [0, 1], as [r, g, b] in [0, 1].
const RAMP = [
  [1.0, 1.0, 0.96],
  [1.0, 0.93, 0.63],
  [0.99, 0.7, 0.3],
  [0.94, 0.36, 0.17],
  [0.74, 0.08, 0.15],
];

export function rampColor(s) {
  const u = Math.min(Math.max(s, 0), 1) * (RAMP.length - 1);
  const k = Math.min(Math.floor(u), RAMP.length - 2), f = u - k;
  return RAMP[k].map((c, i) => c + f * (RAMP[k + 1][i] - c));
}

// Values mapped to [0, 1] over their range; a flat density shows as the ramp's lightest colour.
export function normaliser(values) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) (lo = Math.min(lo, v)), (hi = Math.max(hi, v));
  const span = hi - lo;
  return span > 1e-12 * Math.max(1, Math.abs(hi)) ? (v) => (v - lo) / span : () => 0;
}

// Okabe–Ito for the first eight, as the SVG figures and run.mcap; then hues a golden angle apart.
const PALETTE = [0x0072b2, 0xe69f00, 0x009e73, 0xcc79a7, 0x56b4e9, 0xd55e00, 0xf0e442, 0x000000];
export function droneColor(i) {
  if (i < PALETTE.length) return PALETTE[i];
  const h = ((i - PALETTE.length) * 137.508) % 360, s = 0.65, l = 0.45;
  const f = (n) => {
    const k = (n + h / 30) % 12;
    return Math.round(255 * (l - s * Math.min(l, 1 - l) * Math.max(-1, Math.min(k - 3, 9 - k, 1))));
  };
  return (f(0) << 16) | (f(8) << 8) | f(4);
}
