// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of report pages in headless Chromium. run.sh writes the pages and a list
// of them ($CHOREOSEG_PAGES): [{name, html, expect, joints, measure}], where `expect` is the
// JSON the page was made from (`segment` output or the fixture's hand-built values).
import { test, describe, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync, mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { decodePng, pixelStats } from './png.mjs';

const pages = JSON.parse(readFileSync(process.env.CHOREOSEG_PAGES, 'utf8'));
const outDir = process.env.CHOREOSEG_BROWSER_OUT;
const executablePath = process.env.CHOREOSEG_CHROMIUM || '/usr/bin/chromium';
// A boundary mark sits where the JSON says, to within the page's 0.1 ms rounding.
const kTimeTolerance_s = 0.001;
// After a click the audio may already have played on for a few frames.
const kSeekSlack_s = 0.35;
const kFpsSample_ms = 2000;

let browser, userDataDir;
before(async () => {
  userDataDir = mkdtempSync(join(tmpdir(), 'choreoseg-chromium-'));
  // launchPersistentContext is how playwright takes a --user-data-dir of our own.
  browser = await chromium.launchPersistentContext(userDataDir, {
    executablePath,
    headless: true,
    viewport: { width: 1400, height: 820 },
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--autoplay-policy=no-user-gesture-required',
      '--allow-file-access-from-files'],
  });
});
after(async () => {
  if (browser) await browser.close();
  if (userDataDir) rmSync(userDataDir, { recursive: true, force: true });
});

// Boundary audio times from `segment` JSON (audio_time_s) or the fixture's expectations.
function expectedBoundaries(expect) { return expect.boundaries.map(b => b.audio_time_s); }
function expectedSegmentStarts(expect, offset) {
  return expect.segments.map(s => s.audio_start_s !== undefined ? s.audio_start_s : s.start_s + offset);
}

// The take's span in audio time: the fixture states it, a `segment` JSON gives its clock.
function expectedTakeSpan(expect, duration) {
  if (expect.take_span) return expect.take_span;
  const m = expect.mocap, off = expect.offset_s || 0;
  return [Math.max(0, off), Math.min(duration, off + (m.frames - 1) / m.fps)];
}

async function openPage(spec) {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', e => errors.push(String(e)));
  const requests = [];
  page.on('request', r => requests.push(r.url()));
  await page.goto(pathToFileURL(spec.html).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.choreoseg && window.choreoseg.stats.drawn > 0, null, { timeout: 15000 });
  return { page, errors, requests };
}

for (const spec of pages) describe(spec.name, () => {
  const expect = JSON.parse(readFileSync(spec.expect, 'utf8'));
  // One page per report, opened once: the checks below run in order on it.
  let page, errors, requests;
  before(async () => ({ page, errors, requests } = await openPage(spec)));
  after(async () => { if (page) await page.close(); });
  test(spec.name + ': loads with no console error and reaches no network', async () => {
    await page.waitForTimeout(500);
    assert.deepEqual(errors, []);
    const remote = requests.filter(u => !u.startsWith('file:') && !u.startsWith('data:') && !u.startsWith('blob:'));
    assert.deepEqual(remote, []);
  });

  test(spec.name + ': the timeline opens on the take, not the whole song', async () => {
    const r = await page.evaluate(() => ({ view: window.choreoseg.view, duration: window.choreoseg.data.duration_s }));
    const want = expectedTakeSpan(expect, r.duration);
    assert.ok(Math.abs(r.view.t0 - want[0]) <= kTimeTolerance_s && Math.abs(r.view.t1 - want[1]) <= kTimeTolerance_s,
      `view ${r.view.t0}-${r.view.t1} s, take ${want[0]}-${want[1]} s`);
  });

  test(spec.name + ': the figure and the timeline say what blue, orange and the shading mean', async () => {
    const keys = await page.$$eval('.view .key', els => els.map(e => e.textContent));
    assert.equal(keys.length, 2);
    for (const k of keys) assert.match(k, /left.*right/);
    const timelineKey = await page.$eval('#timeline-key', e => e.textContent);
    assert.match(timelineKey, /symmetric/);
    assert.match(timelineKey, /foot/);
  });

  test(spec.name + ': before the first beat the count is blank and says so', async () => {
    const first = await page.evaluate(() => window.choreoseg.data.beats[0]);
    if (!(first > 0.05)) return;  // a grid from time 0 (or before it): no moment without a count
    await page.evaluate(t => window.choreoseg.seek(t), first / 2);
    await page.waitForTimeout(100);
    const hud = await page.evaluate(() => ({ count: document.getElementById('count').textContent,
      phrase: document.getElementById('phrase').textContent }));
    assert.equal(hud.count.trim(), '');
    assert.equal(hud.phrase, 'before the first beat');
  });

  test(spec.name + ': one boundary mark per boundary of the JSON, at its time', async () => {
    const marks = await page.$$eval('#timeline .boundary', els => els.map(e => Number(e.getAttribute('data-t'))));
    const want = expectedBoundaries(expect);
    assert.equal(marks.length, want.length);
    marks.forEach((t, i) => assert.ok(Math.abs(t - want[i]) <= kTimeTolerance_s, `boundary ${i}: page ${t}, JSON ${want[i]}`));
  });

  test(spec.name + ': clicking a segment seeks the audio to its start and plays it', async () => {
    const starts = expectedSegmentStarts(expect, await page.evaluate(() => window.choreoseg.data.offset_s));
    assert.ok(starts.length >= 2, 'needs two segments');
    const k = Math.floor(starts.length / 2);
    // Zoom so the segment is wide enough to hit, then click its middle.
    await page.evaluate(([a, b]) => window.choreoseg.setView(a - 1, b + 1), [starts[k], starts[k + 1] || starts[k] + 4]);
    const box = await page.locator(`#timeline .segment[data-seg="${k}"] rect`).boundingBox();
    assert.ok(box, 'segment ' + k + ' is drawn');
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    // A page without a soundtrack plays on its own clock; with one, the <audio> element is the clock.
    const readClock = silent => ({ t: silent ? window.choreoseg.now() : document.getElementById('audio').currentTime,
      usable: window.choreoseg.audioUsable });
    const state = await page.evaluate(readClock, !!spec.silent);
    if (!spec.silent) assert.ok(state.usable, 'the <audio> element plays the soundtrack');
    assert.ok(state.t >= starts[k] - 0.01 && state.t <= starts[k] + kSeekSlack_s,
      `clock at ${state.t} s after clicking segment ${k} starting at ${starts[k]} s`);
    await page.waitForTimeout(300);
    const later = await page.evaluate(readClock, !!spec.silent);
    assert.ok(later.t > state.t, 'the segment plays');
  });

  test(spec.name + ': the figure draws every joint of the skeleton in both views', async () => {
    const drawn = await page.evaluate(() => window.choreoseg.stats.jointsDrawn);
    assert.equal(drawn.front, spec.joints);
    assert.equal(drawn.side, spec.joints);
  });

  test(spec.name + ': a screenshot is not blank', async () => {
    await page.evaluate(() => {
      const c = window.choreoseg;
      c.pause();
      c.setView(0, c.data.duration_s);
      c.seek(c.data.segments[1] ? c.data.segments[1].start_s + 0.3 : 1);
    });
    await page.waitForTimeout(200);
    const png = await page.screenshot({ fullPage: true });
    if (outDir) writeFileSync(join(outDir, spec.name + '.png'), png);
    const s = pixelStats(decodePng(png));
    assert.ok(s.variance > 200, 'luminance variance ' + s.variance.toFixed(1));
    assert.ok(s.nonDominantShare > 0.2, 'share of non-background pixels ' + s.nonDominantShare.toFixed(3));
    assert.ok(s.distinctColours > 50, 'distinct colours ' + s.distinctColours);
  });

  test(spec.name + ': playback frame timing (reported, not judged)', async (t) => {
    await page.evaluate(() => { window.choreoseg.stats.rafIntervals.length = 0; window.choreoseg.stats.drawn = 0; window.choreoseg.play(); });
    await page.waitForTimeout(kFpsSample_ms);
    const r = await page.evaluate(() => ({ iv: window.choreoseg.stats.rafIntervals.slice(), drawn: window.choreoseg.stats.drawn }));
    const iv = r.iv.sort((a, b) => a - b);
    const mean = iv.reduce((a, b) => a + b, 0) / Math.max(1, iv.length);
    const p95 = iv[Math.floor(0.95 * (iv.length - 1))] || 0;
    const line = `${spec.name}: ${(1000 / mean).toFixed(1)} fps mean, p95 frame ${p95.toFixed(1)} ms, ` +
      `${r.drawn} figure frames drawn in ${kFpsSample_ms} ms, page ${(statSync(spec.html).size / 1e6).toFixed(2)} MB`;
    t.diagnostic(line);
    console.log('# ' + line);
    if (outDir) writeFileSync(join(outDir, spec.name + '.timing.txt'), line + '\n');
  });
});
