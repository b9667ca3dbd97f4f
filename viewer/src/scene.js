// Plan-to-scene data conversion: pure functions of a parsed plan.json (PLAN_FORMAT.md), no three.js,
// so node's test runner checks them without a browser.
//
// Contract:
// - `buildScene(plan)` returns { legs, regions, footholds, times, samples, swings, hips, duration }.
// - Swing paths: plan.json's `swing` (PLAN_FORMAT.md) gives every planned footstep timed knots from
//   lift-off to touchdown; `footAt` moves the foot linearly in time between consecutive knots, as
//   strider's check assumes. Files written before `swing` existed fall back to `swingIntervals`:
//   per leg, the maximal runs of samples where the leg is absent from `contacts`; the k-th run of a
//   leg is its k-th planned step (footsteps of that leg with phase > 0, in order), and the foot is
//   interpolated linearly from lift-off to touchdown and lifted by 4·h·s·(1−s) (h = SWING_CLEARANCE).
// - Hips: the plan does not carry the robot's hip offsets, so a hip is placed at the initial stance
//   foot's offset from the initial CoM (in the trunk frame), at CoM height.
// - Trunk yaw at t: the mean over legs of the interpolated yaw of the footsteps the leg moves between.
// - Support polygon: the 2-D convex hull of the sample's contacts (hand-written monotone chain, a
//   dozen lines, to keep this module free of dependencies), drawn at their mean height.

/** Foot lift at mid-swing for plans without `swing` knots, in metres. */
export const SWING_CLEARANCE = 0.04;

/** One colour per leg (hex), cycled when a robot has more legs. */
export const LEG_COLOURS = [0xe6194b, 0x3cb44b, 0x4363d8, 0xf58231, 0x911eb4, 0x46f0f0, 0xf032e6, 0xbcf60c];

function fail(msg) {
  throw new Error(`plan.json: ${msg}`);
}

function isVec3(v) {
  return Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x));
}

/** Checks the fields the viewer needs; throws an Error naming the first bad field. */
export function validatePlan(plan) {
  if (!plan || typeof plan !== 'object') fail('not an object');
  if (!plan.robot || !Array.isArray(plan.robot.legs) || plan.robot.legs.length === 0) fail('`robot.legs` missing or empty');
  if (!Array.isArray(plan.regions)) fail('`regions` missing');
  plan.regions.forEach((r, i) => {
    if (!Array.isArray(r.vertices) || r.vertices.length < 3) fail(`regions[${i}].vertices: need at least 3 vertices`);
    r.vertices.forEach((v, j) => { if (!isVec3(v)) fail(`regions[${i}].vertices[${j}] is not [x, y, z]`); });
  });
  if (!Array.isArray(plan.footsteps)) fail('`footsteps` missing');
  plan.footsteps.forEach((f, i) => {
    if (!plan.robot.legs.includes(f.leg)) fail(`footsteps[${i}].leg \`${f.leg}\` is not a leg of the robot`);
    if (!isVec3(f.position)) fail(`footsteps[${i}].position is not [x, y, z]`);
  });
  for (const leg of plan.robot.legs) {
    if (!plan.footsteps.some((f) => f.leg === leg && f.phase === 0)) fail(`no initial (phase 0) footstep for leg \`${leg}\``);
  }
  const samples = plan.motion && plan.motion.samples;
  if (!Array.isArray(samples) || samples.length === 0) fail('`motion.samples` missing or empty');
  samples.forEach((s, i) => {
    if (typeof s.t !== 'number' || !Number.isFinite(s.t)) fail(`motion.samples[${i}].t is not a number`);
    if (i > 0 && s.t < samples[i - 1].t) fail(`motion.samples[${i}].t decreases`);
    if (!isVec3(s.com)) fail(`motion.samples[${i}].com is not [x, y, z]`);
    if (!Array.isArray(s.contacts)) fail(`motion.samples[${i}].contacts missing`);
  });
}

/** Per leg: the list of [startIndex, endIndex] sample runs (inclusive) where the leg is not in contact. */
export function swingIntervals(samples, legs) {
  const out = {};
  for (const leg of legs) {
    const runs = [];
    let start = -1;
    samples.forEach((s, i) => {
      const inContact = s.contacts.some((c) => c.leg === leg);
      if (!inContact && start < 0) start = i;
      if (inContact && start >= 0) { runs.push([start, i - 1]); start = -1; }
    });
    if (start >= 0) runs.push([start, samples.length - 1]);
    out[leg] = runs;
  }
  return out;
}

function lerp(a, b, s) {
  return a + (b - a) * s;
}

/** Checks `plan.swing` (when present); throws an Error naming the first bad field. */
function validateSwing(plan) {
  if (plan.swing === undefined) return;
  if (!Array.isArray(plan.swing)) fail('`swing` is not a list');
  plan.swing.forEach((sw, i) => {
    if (!plan.robot.legs.includes(sw.leg)) fail(`swing[${i}].leg \`${sw.leg}\` is not a leg of the robot`);
    if (!Number.isInteger(sw.footstep) || !plan.footsteps[sw.footstep]) fail(`swing[${i}].footstep is not a footstep index`);
    if (!Array.isArray(sw.knots) || sw.knots.length < 2) fail(`swing[${i}].knots: need at least 2 knots`);
    sw.knots.forEach((q, k) => {
      if (typeof q.t !== 'number' || !Number.isFinite(q.t)) fail(`swing[${i}].knots[${k}].t is not a number`);
      if (k > 0 && q.t < sw.knots[k - 1].t) fail(`swing[${i}].knots[${k}].t decreases`);
      if (!isVec3(q.position)) fail(`swing[${i}].knots[${k}].position is not [x, y, z]`);
    });
  });
}

/**
 * Per leg: { steps, swings } with swings as { t0, t1, from, to, yawFrom, yawTo, knots }. With
 * `plan.swing`, each swing is a footstep's knots (`knots` set); without it, the swing runs from
 * the last stance sample before a contact-free run to the first stance sample after it (or the
 * run's end) and `knots` is null.
 */
export function swingPaths(plan) {
  validateSwing(plan);
  if (Array.isArray(plan.swing) && plan.swing.length > 0) return knotPaths(plan);
  const legs = plan.robot.legs;
  const samples = plan.motion.samples;
  const runs = swingIntervals(samples, legs);
  const out = {};
  for (const leg of legs) {
    const steps = plan.footsteps.filter((f) => f.leg === leg).sort((a, b) => a.phase - b.phase || a.index - b.index);
    const swings = [];
    runs[leg].forEach(([i0, i1], k) => {
      const from = steps[k];
      const to = steps[k + 1] || steps[k];
      if (!from) return;
      const t0 = samples[Math.max(0, i0 - 1)].t;
      const t1 = samples[Math.min(samples.length - 1, i1 + 1)].t;
      swings.push({ t0, t1, from: from.position, to: to.position, yawFrom: from.yaw || 0, yawTo: to.yaw || 0, knots: null });
    });
    out[leg] = { steps, swings };
  }
  return out;
}

/** `swingPaths` from `plan.swing`: per leg, its footsteps' swings in time order. */
function knotPaths(plan) {
  const out = {};
  for (const leg of plan.robot.legs) {
    const steps = plan.footsteps.filter((f) => f.leg === leg).sort((a, b) => a.phase - b.phase || a.index - b.index);
    const swings = plan.swing
      .filter((sw) => sw.leg === leg)
      .map((sw) => {
        const to = plan.footsteps[sw.footstep];
        const k = steps.indexOf(to);
        const from = k > 0 ? steps[k - 1] : to;
        const first = sw.knots[0];
        const last = sw.knots[sw.knots.length - 1];
        return { t0: first.t, t1: last.t, from: first.position, to: last.position, yawFrom: from.yaw || 0, yawTo: to.yaw || 0, knots: sw.knots };
      })
      .sort((a, b) => a.t0 - b.t0);
    out[leg] = { steps, swings };
  }
  return out;
}

/** Position on a swing's knots at time t (t0 <= t < t1): linear between consecutive knots. */
function alongKnots(knots, t) {
  let k = 0;
  while (k + 2 < knots.length && t >= knots[k + 1].t) k++;
  const a = knots[k];
  const b = knots[k + 1];
  const s = b.t > a.t ? Math.min(1, Math.max(0, (t - a.t) / (b.t - a.t))) : 1;
  return [0, 1, 2].map((i) => lerp(a.position[i], b.position[i], s));
}

/** Foot position [x, y, z] and footstep yaw of one leg at time t. */
export function footAt(legPath, t) {
  const { steps, swings } = legPath;
  let pos = steps[0].position;
  let yaw = steps[0].yaw || 0;
  for (const sw of swings) {
    if (t < sw.t0) break;
    if (t >= sw.t1) { pos = sw.to; yaw = sw.yawTo; continue; }
    const s = sw.t1 > sw.t0 ? (t - sw.t0) / (sw.t1 - sw.t0) : 1;
    if (sw.knots) return { position: alongKnots(sw.knots, t), yaw: lerp(sw.yawFrom, sw.yawTo, s), swinging: true };
    const lift = 4 * SWING_CLEARANCE * s * (1 - s);
    return {
      position: [lerp(sw.from[0], sw.to[0], s), lerp(sw.from[1], sw.to[1], s), lerp(sw.from[2], sw.to[2], s) + lift],
      yaw: lerp(sw.yawFrom, sw.yawTo, s),
      swinging: true,
    };
  }
  return { position: pos, yaw, swinging: false };
}

/** Index of the last sample with sample.t <= t (clamped). */
export function sampleIndexAt(samples, t) {
  let lo = 0;
  let hi = samples.length - 1;
  if (t <= samples[0].t) return 0;
  if (t >= samples[hi].t) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (samples[mid].t <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/** Convex hull (counter-clockwise, Andrew's monotone chain) of 2-D points [[x, y], ...]. */
export function convexHull(points) {
  const p = points.map((q) => [q[0], q[1]]).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop();
    lower.push(q);
  }
  const upper = [];
  for (let i = p.length - 1; i >= 0; i--) {
    const q = p[i];
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop();
    upper.push(q);
  }
  upper.pop();
  lower.pop();
  return lower.concat(upper);
}

/** Colour (hex) of a CWC margin: red below 0, yellow near 0, green for margin >= scale. */
export function marginColour(margin, scale) {
  if (typeof margin !== 'number' || !Number.isFinite(margin)) return 0x888888;
  if (margin < 0) return 0xff0000;
  const s = Math.min(1, margin / (scale > 0 ? scale : 1));
  const r = Math.round(255 * (1 - s));
  const g = Math.round(160 + 95 * s);
  return (r << 16) | (g << 8);
}

/** The scene data of a plan; throws an Error naming the bad field on invalid input. */
export function buildScene(plan) {
  validatePlan(plan);
  const legs = plan.robot.legs;
  const samples = plan.motion.samples;
  const paths = swingPaths(plan);
  const com0 = samples[0].com;
  const hips = {};
  for (const leg of legs) {
    const p = paths[leg].steps[0].position;
    hips[leg] = [p[0] - com0[0], p[1] - com0[1]];
  }
  const footholds = plan.footsteps.map((f) => ({
    leg: f.leg,
    legIndex: legs.indexOf(f.leg),
    position: f.position,
    phase: f.phase,
    colour: LEG_COLOURS[legs.indexOf(f.leg) % LEG_COLOURS.length],
  }));
  const margins = samples.map((s) => s.cwc_margin).filter((m) => typeof m === 'number' && Number.isFinite(m));
  const marginMax = margins.length ? Math.max(...margins) : 1;
  return {
    legs,
    regions: plan.regions.map((r) => ({ name: r.name, vertices: r.vertices })),
    footholds,
    samples,
    paths,
    hips,
    marginMax,
    duration: samples[samples.length - 1].t - samples[0].t,
    t0: samples[0].t,
  };
}

/** Robot state at time t: CoM, yaw, feet, stance polygon (2-D hull of contacts), margin, colour. */
export function stateAt(scene, t) {
  const i = sampleIndexAt(scene.samples, t);
  const a = scene.samples[i];
  const b = scene.samples[Math.min(i + 1, scene.samples.length - 1)];
  const s = b.t > a.t ? Math.min(1, Math.max(0, (t - a.t) / (b.t - a.t))) : 0;
  const com = [0, 1, 2].map((k) => lerp(a.com[k], b.com[k], s));
  const feet = {};
  let yawSum = 0;
  for (const leg of scene.legs) {
    const f = footAt(scene.paths[leg], t);
    feet[leg] = f;
    yawSum += f.yaw;
  }
  const yaw = yawSum / scene.legs.length;
  const support = convexHull(a.contacts.map((c) => c.position));
  const supportZ = a.contacts.length ? a.contacts.reduce((z, c) => z + c.position[2], 0) / a.contacts.length : 0;
  const margin = a.cwc_margin;
  return { index: i, com, yaw, feet, support, supportZ, margin, colour: marginColour(margin, scene.marginMax) };
}
