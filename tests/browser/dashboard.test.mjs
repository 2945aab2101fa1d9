// The dashboard in a real browser: Debian's headless Chromium, driven by playwright-core, against
// a real meniscusd (--http) on loopback with a temporary database. The steps share one daemon and
// one page and run in order: a tiny job, then a quick wet simulation (live progress, the job's
// curves, a forced reconnect of the event stream) while the example rheometer log is replayed
// (the run's live view), then the twin once the simulation is compared with the run.
// Screenshots of each view, at 1280 px and phone width, go to MENISCUS_SCREENSHOTS.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFile, spawn, spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import http from 'node:http';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { promisify } from 'node:util';

const env = process.env;
const { chromium } = createRequire(`${env.MENISCUS_NODE_MODULES}/`)('playwright-core');
const run = promisify(execFile);
const shots = env.MENISCUS_SCREENSHOTS;
const examples = env.MENISCUS_EXAMPLES;
const sample = path.join(examples, 'samples/ps500-silicone-eps0.03.json');
const cell = path.join(examples, 'cells/navier-annular.json');
const log = path.join(examples, 'rheometer/annular-ps500-eps0.03.csv');

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const stateName = (state) => String(state).replace(/^JOB_STATE_/, '').toLowerCase();

async function freePort() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

async function waitFor(what, check, timeoutMs, intervalMs = 200) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const value = await check();
    if (value) return value;
    if (Date.now() > deadline) throw new Error(`timed out waiting for ${what}`);
    await sleep(intervalMs);
  }
}

let dir;
let daemon;
let api;
let events;
let url;
let browser;
let page;
const consoleErrors = [];

const cli = async (...args) => (await run(env.MENISCUS, args, { cwd: dir })).stdout;
const cliJson = async (...args) => JSON.parse(await cli(...args, '--json'));
const jobsJson = () => cliJson('jobs', '--api', api);

async function screenshot(name) {
  fs.mkdirSync(shots, { recursive: true });
  await page.screenshot({ path: path.join(shots, `${name}.png`), fullPage: true });
}

// Opens a view and waits until it has loaded.
async function show(hash) {
  await page.evaluate(async (h) => {
    if (location.hash !== h) {
      const changed = new Promise((resolve) => window.addEventListener('hashchange', resolve, { once: true }));
      location.hash = h;
      await changed;
    }
    await window.meniscus.loaded;
  }, hash);
}

before(async () => {
  assert.ok(fs.existsSync(env.MENISCUS_CHROMIUM), `no ${env.MENISCUS_CHROMIUM}: deploy/install-deps.sh installs it`);
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'meniscus-browser-'));
  const [apiPort, eventsPort, httpPort] = [await freePort(), await freePort(), await freePort()];
  api = `tcp://127.0.0.1:${apiPort}`;
  events = `tcp://127.0.0.1:${eventsPort}`;
  url = `http://127.0.0.1:${httpPort}/`;
  const out = fs.openSync(path.join(dir, 'meniscusd.log'), 'w');
  daemon = spawn(env.MENISCUSD, ['--db', path.join(dir, 'meniscus.db'), '--api', api, '--events', events,
    '--http', `127.0.0.1:${httpPort}`, '--workers', '1', '--calibrate', 'off', '--progress-interval', '0.1',
    '--progress-store-interval', '0.5'], { stdio: ['ignore', out, out] });
  await waitFor('meniscusd', async () => {
    try { return (await fetch(`${url}api/status`)).ok; } catch { return false; }
  }, 20000);
  browser = await chromium.launch({
    executablePath: env.MENISCUS_CHROMIUM,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  page.on('console', (message) => { if (message.type() === 'error') consoleErrors.push(message.text()); });
  page.on('pageerror', (error) => consoleErrors.push(error.message));
});

after(async () => {
  if (browser) await browser.close();
  if (daemon) {
    daemon.kill('SIGTERM');
    await new Promise((resolve) => daemon.once('exit', resolve));
  }
  if (process.exitCode) console.log(fs.readFileSync(path.join(dir, 'meniscusd.log'), 'utf8'));
  else fs.rmSync(dir, { recursive: true, force: true });
});

test('meniscusd refuses a dashboard off loopback, saying why', () => {
  const refused = spawnSync(env.MENISCUSD, ['--db', path.join(dir, 'refused.db'), '--http', '0.0.0.0:1',
    '--api', 'tcp://127.0.0.1:1', '--events', 'tcp://127.0.0.1:2'], { encoding: 'utf8', timeout: 20000 });
  assert.notEqual(refused.status, 0);
  assert.match(refused.stderr, /no authentication yet: bind 127\.0\.0\.1 and use an SSH tunnel/);
});

test('the page loads with no console error and its jobs table is `meniscus jobs --json`', async () => {
  const tiny = (await cli('submit', env.MENISCUS_TINY_SCENE, '--api', api, '--tag', 'browser')).trim();
  await waitFor('the tiny job', async () => (await jobsJson()).some((j) => j.id === tiny && stateName(j.state) === 'done'), 60000);
  await page.goto(`${url}#/jobs`);
  await page.waitForFunction(() => document.querySelectorAll('#jobs-table tbody tr').length > 0);
  const shown = await page.$$eval('#jobs-table tbody tr', (rows) => rows.map((r) => [r.dataset.jobId, r.dataset.state]));
  const listed = (await jobsJson()).map((j) => [String(j.id), stateName(j.state)]);
  assert.deepEqual(shown, listed);
  assert.deepEqual(consoleErrors, []);
});

let wetJob;
let acquisition;

test('a job submitted while the page is open appears, and its progress bar advances without a reload', async () => {
  const inspection = path.join(dir, 'inspection.json');
  fs.writeFileSync(inspection, await cli('inspect', log, '--cell', cell, '--sample', sample, '--json'));
  const scene = JSON.parse(await cli('scene', 'auto', '--state', inspection, '--block', '7', '--sample', sample));
  scene.run.strain = 15;  // some 15 s of shear: the live steps below watch it run
  const sceneFile = path.join(dir, 'wet.json');
  fs.writeFileSync(sceneFile, JSON.stringify(scene));
  await page.evaluate(() => { window.loadedOnce = true; });  // gone if the page reloads
  wetJob = (await cli('submit', sceneFile, '--api', api, '--tag', 'browser')).trim();
  const row = `#jobs-table tbody tr[data-job-id="${wetJob}"]`;
  await page.waitForSelector(row, { timeout: 15000 });
  const progress = () => page.$eval(`${row} .progress`, (bar) => Number(bar.dataset.progress));
  const first = await waitFor('progress above 0', async () => { const p = await progress(); return p > 0 && p; }, 60000, 100);
  await waitFor('the progress bar to advance', async () => (await progress()) > first, 30000, 100);
  assert.equal(await page.evaluate(() => window.loadedOnce), true);
  await screenshot('jobs');
});

test("a running job's view draws mu_eff, phi and sigma_yy against strain as it runs", async () => {
  await show(`#/jobs/${wetJob}`);
  const points = () => page.evaluate(() => window.meniscus.job.points.strain.length);
  const first = await waitFor('the first points', async () => { const n = await points(); return n >= 2 && n; }, 30000);
  await waitFor('more points', async () => (await points()) > first, 30000);
  const last = await page.evaluate(() => {
    const p = window.meniscus.job.points;
    return [p.strain.at(-1), p.mu.at(-1), p.phi.at(-1), p.sigma.at(-1)];
  });
  assert.ok(last.every(Number.isFinite) && last[3] > 0, `last point ${last}`);
  await screenshot('job-running');
});

// Reads the stream from `lastEventId` until it gives one event; returns that event's id.
function nextEventId(lastEventId) {
  return new Promise((resolve, reject) => {
    const request = http.get(`${url}events`, { headers: { 'Last-Event-ID': lastEventId } }, (response) => {
      let text = '';
      response.setEncoding('utf8');
      response.on('data', (chunk) => {
        text += chunk;
        const match = /^id: (\S+)\ndata: /m.exec(text);
        if (match) { request.destroy(); resolve(match[1]); }
      });
    });
    request.on('error', (error) => { if (error.code !== 'ECONNRESET') reject(error); });
    setTimeout(() => { request.destroy(); reject(new Error('no event within 20 s')); }, 20000);
  });
}

test('the event stream resumes after a forced reconnect without a gap', async () => {
  const before = await page.evaluate(() => window.meniscus.live.received.length);
  await page.evaluate(() => window.meniscus.live.reconnect());
  await waitFor('events after the reconnect', async () =>
    (await page.evaluate(() => window.meniscus.live.received.length)) >= before + 5, 30000);
  const seqs = await page.evaluate(() => window.meniscus.live.received);
  for (let k = 1; k < seqs.length; ++k) assert.equal(seqs[k], seqs[k - 1] + 1, `after ${seqs[k - 1]} came ${seqs[k]}`);
  // The browser's own reconnect: Last-Event-ID in the header.
  const last = await page.evaluate(() => window.meniscus.live.lastEventId);
  const [boot, seq] = last.split('-');
  assert.equal(await nextEventId(last), `${boot}-${Number(seq) + 1}`);
});

test("an experiment run's view follows `meniscus acquire` live, steady blocks marked", async () => {
  acquisition = run(env.MENISCUS, ['acquire', log, '--cell', cell, '--sample', sample, '--speed', '100',
    '--api', api, '--outbox', path.join(dir, 'outbox')], { cwd: dir });
  await waitFor('the run', async () => (await (await fetch(`${url}api/runs`)).json()).runs.length > 0, 20000);
  await show('#/runs/1');
  const steadyShown = () => page.evaluate(() => window.meniscus.run.steadyMask().filter(Boolean).length);
  await waitFor('a steady block marked', steadyShown, 60000);
  const live = await page.evaluate(() => window.meniscus.run.points.length);
  await waitFor('samples arriving', async () => (await page.evaluate(() => window.meniscus.run.points.length)) > live, 30000);
  await screenshot('run-live');
  await acquisition;
  await waitFor('every steady block', async () => {
    const steady = await cliJson('steady', '1', '--api', api);
    const blocks = steady.blocks.filter((b) => b.steady).length;
    return blocks > 0 && (await page.evaluate(() => window.meniscus.run.blocks.filter((b) => b.steady).length)) === blocks;
  }, 20000);
  await screenshot('run');
});

test('after the replay the twin shows every steady state and the comparisons of `meniscus compare RUN --json`', async () => {
  await show('#/twin/1');
  await waitFor('the simulation', async () => (await jobsJson()).some((j) => j.id === wetJob && stateName(j.state) === 'done'), 120000, 500);
  const compared = await waitFor('a comparison', async () => { const c = await cliJson('compare', '1', '--api', api); return c.length > 0 && c; }, 30000);
  await waitFor('the comparison table', async () =>
    (await page.$$('#comparisons-table tbody tr')).length === compared.length, 15000);
  const steady = (await cliJson('steady', '1', '--api', api)).blocks.filter((b) => b.steady).length;
  assert.equal(await page.evaluate(() => window.meniscus.twin.experimentPoints()), steady);
  const rows = await page.$$eval('#comparisons-table tbody tr', (trs) => trs.map((tr) => ({
    id: tr.dataset.comparisonId,
    values: [...tr.querySelectorAll('td[data-value]')].map((td) => Number(td.dataset.value)),
  })));
  const expected = compared.map((c) => ({
    id: String(c.comparison_id),
    values: [c.inertial_number, c.experiment.mu_eff, c.simulation.mu_eff, c.z_mu_eff, c.experiment.solid_fraction,
      c.simulation.solid_fraction, c.z_solid_fraction].map(Number),
  }));
  assert.deepEqual(rows, expected);
  await screenshot('twin');
});

test('every view fits 1280 px and a phone without sideways scrolling', async () => {
  for (const [name, width, height] of [['', 1280, 900], ['-phone', 390, 844]]) {
    await page.setViewportSize({ width, height });
    for (const [view, hash] of [['jobs', '#/jobs'], ['job', `#/jobs/${wetJob}`], ['run', '#/runs/1'], ['twin', '#/twin/1']]) {
      await show(hash);
      await sleep(300);  // the plots follow the width
      const [scroll, client] = await page.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.clientWidth]);
      assert.ok(scroll <= client, `${view} at ${width} px: ${scroll} px wide`);
      if (name || view === 'job') await screenshot(`${view}${name}`);
    }
  }
  assert.deepEqual(consoleErrors, []);
});
