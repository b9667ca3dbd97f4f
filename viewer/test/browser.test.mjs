// Headless-Chromium test of plan.html (Debian's chromium driven by playwright-core).
// Usage: node test/browser.test.mjs PLAN_HTML [SCREENSHOT_PNG]
// Checks: no console errors or page errors; window.striderScene.ready; the foothold count equals
// plan.json's footsteps; the canvas is not blank (pixel variance of the WebGL canvas); the
// screenshots at t = 0 and at mid-plan differ. Optionally saves the mid-plan screenshot.
import { chromium } from 'playwright-core';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import assert from 'node:assert/strict';

const page_path = process.argv[2];
if (!page_path) {
  console.error('usage: node test/browser.test.mjs PLAN_HTML [SCREENSHOT_PNG]');
  process.exit(2);
}
const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const userDataDir = mkdtempSync(join(tmpdir(), 'strider-chromium-'));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath,
  headless: true,
  viewport: { width: 1000, height: 700 },
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--no-first-run',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
let failed = false;
try {
  const page = context.pages()[0] || (await context.newPage());
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  // Offline: any network request is an error (the page must be self-contained).
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:')) return route.continue();
    errors.push(`network request: ${url}`);
    return route.abort();
  });
  await page.goto('file://' + resolve(page_path));
  await page.waitForFunction(() => window.striderScene !== undefined, null, { timeout: 20000 });
  const info = await page.evaluate(() => {
    const plan = JSON.parse(document.getElementById('strider-plan').textContent);
    const s = window.striderScene;
    return { ready: s.ready, error: s.error, footholds: s.footholds, expected: plan.footsteps.length, swingPaths: s.swingPaths, swings: (plan.swing || []).length, duration: s.duration, t0: s.t0 };
  });
  assert.equal(info.ready, true, `viewer not ready: ${info.error}`);
  assert.equal(info.footholds, info.expected, 'foothold count');
  assert.equal(info.swingPaths, info.swings, 'swing path count');
  // Pixel variance of the WebGL canvas (preserveDrawingBuffer is on).
  const variance = () => page.evaluate(() => {
    const src = document.querySelector('#strider-view canvas');
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let sum = 0; let sq = 0; const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) { const l = (d[i] + d[i + 1] + d[i + 2]) / 3; sum += l; sq += l * l; }
    const mean = sum / n;
    return sq / n - mean * mean;
  });
  await page.evaluate((t) => window.striderScene.setTime(t), info.t0);
  const v0 = await variance();
  const shot0 = await page.screenshot();
  await page.evaluate((t) => window.striderScene.setTime(t), info.t0 + info.duration / 2);
  const v1 = await variance();
  const shot1 = await page.screenshot();
  assert.ok(v0 > 10, `canvas looks blank at t = 0 (pixel variance ${v0.toFixed(2)})`);
  assert.ok(v1 > 10, `canvas looks blank at mid-plan (pixel variance ${v1.toFixed(2)})`);
  assert.ok(!shot0.equals(shot1), 'screenshots at t = 0 and mid-plan are identical');
  const time = await page.evaluate(() => window.striderScene.time);
  assert.ok(Math.abs(time - (info.t0 + info.duration / 2)) < 1e-9, 'setTime moved the slider time');
  assert.deepEqual(errors, [], 'console errors');
  if (process.argv[3]) writeFileSync(process.argv[3], shot1);
  console.log(`ok: ${info.footholds} footholds, ${info.swingPaths} swing paths, duration ${info.duration.toFixed(3)} s, pixel variance ${v0.toFixed(1)} / ${v1.toFixed(1)}, screenshots differ, no console errors`);
} catch (e) {
  failed = true;
  console.error(`FAILED: ${e.message}`);
} finally {
  await context.close();
  rmSync(userDataDir, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
