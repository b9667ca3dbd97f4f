// Unit tests of the plan-to-scene conversion (node's test runner): node --test test/unit.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { buildScene, stateAt, swingIntervals, footAt, convexHull, sampleIndexAt, SWING_CLEARANCE, validatePlan } from '../src/scene.js';

const steps = JSON.parse(readFileSync(new URL('../../docs/steps/plan.json', import.meta.url), 'utf8'));

// A two-leg toy plan: leg A swings from x = 0 to x = 1 between t = 1 and t = 3 (absent at t = 2).
function toy() {
  const c = (leg, x) => ({ leg, position: [x, leg === 'A' ? 0.1 : -0.1, 0], normal: [0, 0, 1] });
  return {
    format: 'strider-plan/1',
    robot: { name: 'toy', legs: ['A', 'B'] },
    regions: [{ name: 'R', vertices: [[-1, -1, 0], [2, -1, 0], [2, 1, 0], [-1, 1, 0]] }],
    footsteps: [
      { index: 0, leg: 'A', position: [0, 0.1, 0], yaw: 0, phase: 0 },
      { index: 1, leg: 'B', position: [0, -0.1, 0], yaw: 0, phase: 0 },
      { index: 2, leg: 'A', position: [1, 0.1, 0], yaw: 0.4, phase: 1 },
    ],
    motion: {
      samples: [
        { t: 0, com: [0, 0, 0.2], contacts: [c('A', 0), c('B', 0)], cwc_margin: 1 },
        { t: 1, com: [0.2, 0, 0.2], contacts: [c('A', 0), c('B', 0)], cwc_margin: 0.5 },
        { t: 2, com: [0.4, 0, 0.2], contacts: [c('B', 0)], cwc_margin: -0.1 },
        { t: 3, com: [0.6, 0, 0.2], contacts: [c('A', 1), c('B', 0)], cwc_margin: 2 },
      ],
    },
  };
}

test('swing intervals are the runs of samples without contact', () => {
  const s = toy().motion.samples;
  assert.deepEqual(swingIntervals(s, ['A', 'B']), { A: [[2, 2]], B: [] });
});

test('the foot moves from lift-off to touchdown with the clearance at mid-swing', () => {
  const scene = buildScene(toy());
  const path = scene.paths.A;
  assert.equal(path.swings.length, 1);
  assert.equal(path.swings[0].t0, 1);
  assert.equal(path.swings[0].t1, 3);
  assert.deepEqual(footAt(path, 0.5).position, [0, 0.1, 0]);
  const mid = footAt(path, 2);
  assert.equal(mid.swinging, true);
  assert.ok(Math.abs(mid.position[0] - 0.5) < 1e-12);
  assert.ok(Math.abs(mid.position[2] - SWING_CLEARANCE) < 1e-12);
  assert.ok(Math.abs(mid.yaw - 0.2) < 1e-12);
  assert.deepEqual(footAt(path, 3).position, [1, 0.1, 0]);
  assert.deepEqual(footAt(scene.paths.B, 2).position, [0, -0.1, 0]);
});

test('with `swing` knots the foot follows them linearly in time', () => {
  const p = toy();
  p.swing = [{ footstep: 2, leg: 'A', phase: 1, knots: [
    { t: 1, position: [0, 0.1, 0] },
    { t: 1.5, position: [0.05, 0.1, 0.06] },
    { t: 2.5, position: [0.95, 0.1, 0.06] },
    { t: 3, position: [1, 0.1, 0] },
  ] }];
  const path = buildScene(p).paths.A;
  assert.equal(path.swings.length, 1);
  assert.equal(path.swings[0].knots.length, 4);
  assert.deepEqual(footAt(path, 0.5).position, [0, 0.1, 0]);
  const up = footAt(path, 1.25).position;
  assert.ok(Math.abs(up[0] - 0.025) < 1e-12 && Math.abs(up[2] - 0.03) < 1e-12);
  const mid = footAt(path, 2);
  assert.equal(mid.swinging, true);
  assert.ok(Math.abs(mid.position[0] - 0.5) < 1e-12 && Math.abs(mid.position[2] - 0.06) < 1e-12);
  assert.ok(Math.abs(mid.yaw - 0.2) < 1e-12);
  assert.deepEqual(footAt(path, 3).position, [1, 0.1, 0]);
  const bad = toy();
  bad.swing = [{ footstep: 2, leg: 'A', phase: 1, knots: [{ t: 2, position: [0, 0, 0] }, { t: 1, position: [1, 0, 0] }] }];
  assert.throws(() => buildScene(bad), /swing\[0\]\.knots\[1\]\.t decreases/);
});

test('state interpolates the CoM and colours the margin', () => {
  const scene = buildScene(toy());
  const st = stateAt(scene, 1.5);
  assert.ok(Math.abs(st.com[0] - 0.3) < 1e-12);
  assert.equal(st.index, 1);
  assert.equal(stateAt(scene, 2).colour, 0xff0000); // negative margin: red
  assert.equal(stateAt(scene, 3).colour, 0x00ff00); // the largest margin: green
  assert.equal(sampleIndexAt(scene.samples, 99), 3);
  assert.deepEqual(scene.hips, { A: [0, 0.1], B: [0, -0.1] });
});

test('support polygon is the convex hull of the contacts', () => {
  assert.deepEqual(convexHull([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]]), [[0, 0], [1, 0], [1, 1], [0, 1]]);
});

test('steps.json: one foothold per footstep, one swing per planned step', () => {
  const scene = buildScene(steps);
  assert.equal(steps.swing.length, steps.footsteps.length - steps.robot.legs.length);
  assert.ok(Object.values(scene.paths).every((p) => p.swings.every((sw) => sw.knots && sw.knots.length >= 2)));
  assert.equal(scene.footholds.length, steps.footsteps.length);
  assert.equal(scene.footholds.length, 52);
  for (const leg of steps.robot.legs) {
    const planned = steps.footsteps.filter((f) => f.leg === leg && f.phase > 0).length;
    assert.equal(scene.paths[leg].swings.length, planned, `swings of ${leg}`);
  }
  // At the end every foot stands on its last footstep.
  const end = stateAt(scene, scene.t0 + scene.duration);
  for (const leg of steps.robot.legs) {
    const last = steps.footsteps.filter((f) => f.leg === leg).at(-1);
    assert.deepEqual(end.feet[leg].position, last.position);
  }
  // Four stance feet at t = 0: the support polygon has four corners.
  assert.equal(stateAt(scene, 0).support.length, 4);
});

test('bad plans are rejected with the field named', () => {
  const p = toy();
  p.footsteps[2].leg = 'Z';
  assert.throws(() => validatePlan(p), /footsteps\[2\]\.leg `Z` is not a leg/);
  const q = toy();
  q.motion.samples[2].t = 0.5;
  assert.throws(() => validatePlan(q), /motion\.samples\[2\]\.t decreases/);
  const r = toy();
  r.footsteps.splice(1, 1);
  assert.throws(() => buildScene(r), /no initial \(phase 0\) footstep for leg `B`/);
});
