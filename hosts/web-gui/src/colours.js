// What a candidate's colour says: its method, a quality its synthesis recorded, its cost in the last selection, or
// how it fared in an evaluation (successes over trials).
import * as THREE from 'three';

import { qualityOf } from './candidates.js';

const CATEGORIES = [0x4c78a8, 0xf58518, 0x54a24b, 0xe45756, 0x72b7b2, 0xb279a2, 0xff9da6, 0x9d755d];
const MISSING = new THREE.Color(0x9aa4ae);

// 0 → dark blue, 1 → yellow (a viridis-like ramp that reads in grey too).
export function ramp(t) {
  const x = Math.min(1, Math.max(0, t));
  return new THREE.Color().setHSL(0.7 - 0.55 * x, 0.75, 0.25 + 0.4 * x);
}


export function successRateOf(candidate) {
  const e = candidate.evaluation;
  return e && e.trials > 0 ? e.successes / e.trials : undefined;
}

// The value a mode colours by, for filters; undefined when a candidate has none.
export function valueOf(candidate, mode, costs) {
  if (mode === 'quality') return qualityOf(candidate);
  if (mode === 'cost') return costs ? costs.get(candidate.id) : undefined;
  if (mode === 'evaluation') return successRateOf(candidate);
  return candidate.method;
}

// {colours, legend}: a THREE.Color per candidate and a line saying what the colours mean.
export function colour(candidates, mode, costs = null) {
  if (mode === 'method') {
    const colours = candidates.map((c) => new THREE.Color(CATEGORIES[Math.abs(c.method) % CATEGORIES.length]));
    const methods = [...new Set(candidates.map((c) => c.method))].sort((a, b) => a - b);
    return { colours, legend: `colour: method type (${methods.join(', ')})` };
  }
  const values = candidates.map((c) => valueOf(c, mode, costs));
  const known = values.filter((v) => v !== undefined);
  if (known.length === 0) {
    return { colours: candidates.map(() => MISSING.clone()), legend: `no candidate has a ${mode}: all grey` };
  }
  const low = Math.min(...known);
  const high = Math.max(...known);
  const span = high > low ? high - low : 1;
  // Low cost is good, high quality and success are good: yellow is always the good end.
  const good = (v) => (mode === 'cost' ? (high - v) / span : (v - low) / span);
  const colours = values.map((v) => (v === undefined ? MISSING.clone() : ramp(good(v))));
  return { colours, legend: `colour: ${mode} ${low.toPrecision(3)} … ${high.toPrecision(3)} (yellow is better; grey: none)` };
}
