// The Meniscus dashboard. Every number comes from meniscusd: the JSON endpoints under /api/ (the
// bus queries in protobuf's JSON mapping) and the Server-Sent Events at /events (the daemon's own
// events, with ids to resume from). Plots are uPlot's; this file only arranges data for them.
'use strict';

// ---------------------------------------------------------------------------------------------
// Data from the daemon

async function api(path) {
  const response = await fetch(path);
  const body = await response.json();
  if (!response.ok) throw new Error(`${path}: ${body.message || response.status}`);
  return body;
}

// Protobuf's JSON prints 64-bit integers as strings.
const num = (value) => (value === undefined || value === null || value === '' ? NaN : Number(value));
const fmt = (value, digits = 4) => (Number.isFinite(num(value)) ? num(value).toPrecision(digits) : '–');
const stateName = (state) => String(state || '').replace(/^(JOB|RUN)_STATE_/, '').toLowerCase();
const localTime = (unixMs) => (num(unixMs) > 0 ? new Date(num(unixMs)).toLocaleString() : '–');
const el = (tag, attributes = {}, ...children) => {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === 'class') node.className = value;
    else if (key.startsWith('data-')) node.setAttribute(key, value);
    else node[key] = value;
  }
  for (const child of children) node.append(child);
  return node;
};

// The event stream. `hello` says where a new stream starts (then the views load); `reset` that
// the resume point is gone (the views reload). Ids are "<boot>-<seq>", consecutive per daemon.
class LiveEvents {
  constructor(onEvent, onReload) {
    this.onEvent = onEvent;
    this.onReload = onReload;
    this.lastEventId = null;
    this.received = [];  // seqs, for the tests' gap check
    this.connected = false;
  }

  connect() {
    const url = this.lastEventId ? `/events?last_event_id=${encodeURIComponent(this.lastEventId)}` : '/events';
    const source = new EventSource(url);
    this.source = source;
    source.onopen = () => this.setConnected(true);
    source.onerror = () => this.setConnected(false);  // EventSource reconnects with Last-Event-ID
    source.addEventListener('hello', (e) => { this.lastEventId = e.lastEventId; this.onReload('hello'); });
    source.addEventListener('reset', (e) => { this.lastEventId = e.lastEventId; this.onReload('reset'); });
    source.onmessage = (e) => {
      this.lastEventId = e.lastEventId;
      this.received.push(Number(e.lastEventId.split('-')[1]));
      this.onEvent(JSON.parse(e.data));
    };
  }

  // Closes the stream and opens a new one from the last id seen.
  reconnect() {
    if (this.source) this.source.close();
    this.connect();
  }

  setConnected(on) {
    this.connected = on;
    const badge = document.getElementById('live');
    badge.className = on ? 'live on' : 'live off';
    badge.textContent = on ? 'live' : 'reconnecting…';
  }
}

// ---------------------------------------------------------------------------------------------
// Plots

const palette = ['#1f6feb', '#e36209', '#1a7f37', '#8250df', '#cf222e', '#0a7ea4', '#bf8700', '#57606a'];
const steadyColour = '#e36209';

function plotPanel(container, title) {
  const panel = el('div', { class: 'plot' }, el('h4', {}, title));
  const chart = el('div');
  const legend = el('div', { class: 'legend' });
  panel.append(chart, legend);
  container.append(panel);
  return { panel, chart, legend };
}

function plotWidth(panel) {
  return Math.max(200, panel.clientWidth - 18);
}

// Axis ranges with a margin, so that no point sits on the frame; a single value gets +-5 %.
const padded = (logScale) => (u, min, max) => {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return logScale ? [1e-4, 1] : [0, 1];
  if (logScale) return [min / 1.6, max * 1.6];
  const span = Math.max(max - min, 0.1 * Math.abs(max), 1e-12);
  return [min - 0.08 * span, max + 0.08 * span];
};
// Tick labels of a linear axis with as many decimals as the tick spacing needs (uPlot's default
// stops at three, so that 0.2055 and 0.2060 both read 0.206).
const linearTicks = (u, splits, axis, space, incr) => {
  const decimals = Math.min(12, Math.max(0, -Math.floor(Math.log10(incr) + 1e-9)));
  return splits.map((v) => (v == null ? '' : v.toFixed(decimals)));
};
// Tick labels of a logarithmic axis: 1e-4 rather than uPlot's rounded 0.
const logTicks = (u, splits) => splits.map((v) => (v == null ? '' : v >= 1e-3 && v < 1e4 ? String(+v.toPrecision(3)) : v.toExponential(0)));

function legendEntry(legend, label, colour, line, hollow = false) {
  const style = hollow ? `border:2px solid ${colour};background:#fff` : `background:${colour}`;
  legend.append(el('span', {}, el('i', { class: line ? 'line' : '', style }), label));
}

// Quantities against one x (time or strain): `series` [{label, colour, width, dash}].
class LinePlot {
  constructor(container, { title, xLabel, yLabel, series, sync }) {
    this.parts = plotPanel(container, title);
    this.series = series;
    for (const s of series) legendEntry(this.parts.legend, s.label, s.colour, true);
    const options = {
      width: plotWidth(this.parts.panel),
      height: 220,
      legend: { show: false },
      cursor: sync ? { sync: { key: sync } } : {},
      scales: { x: { time: false }, y: { range: padded(false) } },
      axes: [{ label: xLabel, values: linearTicks }, { label: yLabel, size: 60, values: linearTicks }],
      series: [{}, ...series.map((s) => ({
        label: s.label, stroke: s.colour, width: s.width || 1.5, dash: s.dash, spanGaps: false,
        points: { show: false },
      }))],
    };
    this.plot = new uPlot(options, [[], ...series.map(() => [])], this.parts.chart);
    new ResizeObserver(() => this.plot.setSize({ width: plotWidth(this.parts.panel), height: 220 }))
      .observe(this.parts.panel);
  }

  setData(x, ys) {
    this.points = x.length;
    this.plot.setData([x, ...ys]);
  }
}

// Points with error bars and lines, each series with x values of its own (uPlot's mode 2):
// `series` [{label, x, y, y_err, line, colour}].
class ScatterPlot {
  constructor(container, { title, xLabel, yLabel, logX }) {
    this.parts = plotPanel(container, title);
    this.title = title;
    this.xLabel = xLabel;
    this.yLabel = yLabel;
    this.logX = logX;
    this.plot = null;
  }

  setSeries(series) {
    this.series = series;
    if (this.plot) this.plot.destroy();
    this.parts.legend.replaceChildren();
    const options = [{}];
    const data = [null];
    for (const s of series) {
      const xs = s.x.map(Number);
      const ys = s.y.map(Number);
      const simulated = s.label.startsWith('simulation ');  // hollow points: told from the lab's
      legendEntry(this.parts.legend, s.label, s.colour, s.line, simulated && !s.line);
      if (s.line) {
        options.push({ label: s.label, stroke: s.colour, width: 2, points: { show: false } });
        data.push([xs, ys]);
        continue;
      }
      options.push({
        label: s.label, stroke: s.colour, paths: () => null,
        points: { show: true, size: simulated ? 10 : 8, width: 2, fill: simulated ? '#fff' : s.colour,
                  stroke: s.colour, filter: (u, i) => u.data[i][0].map((_, k) => k) },
      });
      data.push([xs, ys]);
      (s.y_err || []).forEach((err, k) => {  // one vertical segment per error bar
        if (!(Number(err) > 0)) return;
        options.push({ label: `${s.label} error`, stroke: s.colour, width: 1.5, points: { show: false } });
        data.push([[xs[k], xs[k]], [ys[k] - Number(err), ys[k] + Number(err)]]);
      });
    }
    if (series.length === 0) {  // uPlot's mode 2 needs a series: an empty one
      options.push({ label: '', stroke: 'transparent', points: { show: false } });
      data.push([[], []]);
      this.parts.legend.append(el('span', {}, 'no points yet'));
    }
    this.plot = new uPlot({
      mode: 2,
      width: plotWidth(this.parts.panel),
      height: 260,
      legend: { show: false },
      scales: { x: { time: false, distr: this.logX ? 3 : 1, range: padded(this.logX) },
                y: { range: padded(false) } },
      axes: [{ label: this.xLabel, values: this.logX ? logTicks : linearTicks },
             { label: this.yLabel, size: 60, values: linearTicks }],
      series: options,
    }, data, this.parts.chart);
    if (!this.observer) {
      this.observer = new ResizeObserver(() => this.plot &&
        this.plot.setSize({ width: plotWidth(this.parts.panel), height: 260 }));
      this.observer.observe(this.parts.panel);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Jobs

const jobs = {
  rows: new Map(),  // job id -> <tr>

  // Rows already shown keep what the events told them when the stored progress (saved every few
  // seconds) is behind.
  async load() {
    const reply = await api('/api/jobs?limit=200');
    const list = reply.jobs || [];
    const rows = list.map((j) => {
      const id = String(j.id);
      if (!this.rows.has(id)) return this.row(j);
      const tr = this.rows.get(id);
      const shown = num(tr.querySelector('.progress').dataset.progress);
      const final = ['done', 'failed', 'cancelled'].includes(stateName(j.state));
      this.update(id, final || num(j.progress_fraction) > shown ? j : { state: j.state });
      return tr;
    });
    document.querySelector('#jobs-table tbody').replaceChildren(...rows);
    document.getElementById('jobs-empty').hidden = list.length > 0;
  },

  row(job) {
    const id = String(job.id);
    const bar = el('div', { class: 'bar' });
    const progress = el('div', { class: 'progress', 'data-progress': '0' }, bar);
    const tr = el('tr', { class: 'link', 'data-job-id': id },
      el('td', { class: 'num' }, id), el('td', {}, job.name || ''),
      el('td', { class: 'state' }), el('td', {}, progress),
      el('td', { class: 'num wide strain' }), el('td', { class: 'num wide' }, String(job.particles || '')),
      el('td', { class: 'wide' }, localTime(job.submitted_unix_ms)));
    tr.onclick = () => { location.hash = `#/jobs/${id}`; };
    this.rows.set(id, tr);
    this.update(id, job);
    return tr;
  },

  // A row from a Job or a JobProgress / JobDone event.
  update(id, { state, progress_fraction: reported, strain, target_strain: target }) {
    let fraction = reported;
    const tr = this.rows.get(id);
    if (!tr) return;
    if (stateName(state) === 'done') fraction = 1;
    if (state) {
      const name = stateName(state);
      tr.dataset.state = name;
      const cell = tr.querySelector('.state');
      cell.textContent = name;
      cell.className = `state state-${name}`;
    }
    if (fraction !== undefined) {
      const progress = tr.querySelector('.progress');
      progress.dataset.progress = String(num(fraction));
      progress.firstChild.style.width = `${Math.min(100, 100 * num(fraction))}%`;
      progress.title = `${Math.round(100 * num(fraction))} %`;
    }
    if (strain !== undefined) tr.querySelector('.strain').textContent = `${fmt(strain, 3)} / ${fmt(target, 3)}`;
  },

  onEvent(topic, event) {
    const body = event.job_progress || event.job_done;
    if (!body) return;
    const id = String(body.job_id);
    if (!this.rows.has(id)) { this.load(); return; }  // a job this page has not seen yet
    if (event.job_progress) this.update(id, { state: 'JOB_STATE_RUNNING', ...body });
    else this.update(id, { state: body.state, ...(body.state === 'JOB_STATE_DONE' ? { progress_fraction: 1 } : {}) });
  },
};

// One job: its curves as it runs (progress events), then its stored series and summary.
const job = {
  id: null,
  points: { strain: [], mu: [], phi: [], sigma: [] },

  build() {
    const plots = document.getElementById('job-plots');
    plots.replaceChildren();
    const common = { xLabel: 'shear strain γ [–]', sync: 'job' };
    this.plots = [
      new LinePlot(plots, { ...common, title: 'Effective friction', yLabel: 'μ_eff [–]',
        series: [{ label: 'μ_eff = σ_xy / σ_yy', colour: palette[0] }] }),
      new LinePlot(plots, { ...common, title: 'Solid fraction', yLabel: 'φ [–]',
        series: [{ label: 'φ', colour: palette[2] }] }),
      new LinePlot(plots, { ...common, title: 'Normal stress', yLabel: 'σ_yy [Pa]',
        series: [{ label: 'σ_yy', colour: palette[3] }] }),
    ];
  },

  async show(id) {
    this.id = String(id);
    this.points = { strain: [], mu: [], phi: [], sigma: [] };
    if (!this.plots) this.build();
    const { job: info } = await api(`/api/jobs/${id}?include_scene=true`);
    document.getElementById('job-title').textContent = `Job ${id}: ${info.name}`;
    document.getElementById('job-scene').textContent = JSON.stringify(info.scene, null, 2);
    this.showState(info);
    if (stateName(info.state) === 'done') {
      await this.loadResult();
      return;
    }
    document.querySelector('#job-summary tbody').replaceChildren();
    // The curve so far, from the events the daemon still holds, then live.
    const logged = await api(`/api/events?topic=${encodeURIComponent(`job/${id}/progress`)}`);
    for (const entry of logged.events) this.addProgress(entry.event.job_progress, false);
    this.draw();
  },

  showState(info) {
    const state = stateName(info.state);
    const fraction = state === 'done' ? 1 : num(info.progress_fraction);
    document.getElementById('job-state').textContent =
      `${state}; strain ${fmt(info.strain, 3)} of ${fmt(info.target_strain, 3)}; ${info.particles} grains` +
      (info.message ? `; ${info.message}` : '');
    document.querySelector('#view-job .progress .bar').style.width = `${100 * (fraction || 0)}%`;
  },

  addProgress(progress, redraw = true) {
    if (!progress || progress.phase !== 'shear' || !(num(progress.strain) > 0)) return;
    const p = this.points;
    if (p.strain.length && num(progress.strain) <= p.strain[p.strain.length - 1]) return;
    p.strain.push(num(progress.strain));
    p.mu.push(num(progress.mu_eff));
    p.phi.push(num(progress.solid_fraction));
    p.sigma.push(num(progress.normal_stress_pa));
    if (redraw) this.draw();
  },

  draw() {
    const p = this.points;
    this.plots[0].setData(p.strain, [p.mu]);
    this.plots[1].setData(p.strain, [p.phi]);
    this.plots[2].setData(p.strain, [p.sigma]);
  },

  async loadResult() {
    const result = await api(`/api/jobs/${this.id}/result?include_series=true&max_points=2000`);
    this.showState(result.job);
    const series = result.series || [];
    this.points = {
      strain: series.map((s) => num(s.strain)), mu: series.map((s) => num(s.mu_eff)),
      phi: series.map((s) => num(s.solid_fraction)), sigma: series.map((s) => num(s.normal_stress_pa)),
    };
    this.draw();
    const s = result.summary;
    const rows = [
      ['μ_eff', `${fmt(s.mu_eff)} ± ${fmt(s.mu_eff_err, 2)}`],
      ['φ', `${fmt(s.solid_fraction)} ± ${fmt(s.solid_fraction_err, 2)}`],
      ['inertial number I', fmt(s.inertial_number)],
      ['reduced pressure P*', s.reduced_pressure === undefined || s.reduced_pressure === null ? 'dry' : fmt(s.reduced_pressure)],
      ['normal stress σ_n', `${fmt(s.normal_stress_pa)} Pa`],
      ['shear rate', `${fmt(s.shear_rate_per_s)} 1/s`],
      ['coordination Z', fmt(s.coordination)],
      ['grains', String(s.particles)],
      ['strain (steady from)', `${fmt(s.strain, 3)} (${fmt(s.steady_from_strain, 3)})`],
      ['κ, time step', `${fmt(s.kappa, 3)}, ${fmt(s.timestep_s, 3)} s`],
      ['wall, CPU', `${fmt(s.wall_s, 3)} s, ${fmt(s.cpu_s, 3)} s`],
      ['status', s.status],
    ];
    document.querySelector('#job-summary tbody').replaceChildren(
      ...rows.map(([k, v]) => el('tr', {}, el('th', {}, k), el('td', { class: 'num' }, v))));
  },

  onEvent(topic, event) {
    if (this.id === null) return;
    if (event.job_progress && String(event.job_progress.job_id) === this.id) {
      this.addProgress(event.job_progress);
      document.querySelector('#view-job .progress .bar').style.width =
        `${100 * num(event.job_progress.progress_fraction)}%`;
    }
    if (event.job_done && String(event.job_done.job_id) === this.id) this.show(this.id);
  },
};

// ---------------------------------------------------------------------------------------------
// Experiment runs

const runs = {
  async load() {
    const { runs: list = [] } = await api('/api/runs?limit=200');
    const tbody = document.querySelector('#runs-table tbody');
    tbody.replaceChildren(...list.map((r) => {
      const tr = el('tr', { class: 'link', 'data-run-id': String(r.id) },
        el('td', { class: 'num' }, String(r.id)), el('td', {}, r.name || r.file || ''),
        el('td', { class: `state-${stateName(r.state)}` }, stateName(r.state)),
        el('td', { class: 'num' }, String(r.points || 0)), el('td', { class: 'num' }, String(r.steady_states || 0)),
        el('td', { class: 'wide' }, localTime(r.started_unix_ms)));
      tr.onclick = () => { location.hash = `#/runs/${r.id}`; };
      return tr;
    }));
    document.getElementById('runs-empty').hidden = list.length > 0;
    return list;
  },
};

// One run while it is acquired: the raw channels and the derived rheology against time, with the
// steady blocks marked (the block's points in the steady strain window, and its mean).
const run = {
  id: null,
  points: [],
  blocks: [],

  build() {
    const plots = document.getElementById('run-plots');
    plots.replaceChildren();
    const channel = (title, yLabel, colour, withMean) => new LinePlot(plots, {
      title, yLabel, xLabel: 'time t [s]', sync: 'run',
      series: [{ label: title, colour }, { label: 'steady block', colour: steadyColour, width: 2.5 },
               ...(withMean ? [{ label: 'steady-state mean', colour: '#1d2430', width: 2, dash: [8, 5] }] : [])],
    });
    this.plots = {
      torque: channel('Torque', 'T [mN·m]', palette[0], false),
      gap: channel('Gap', 'h [mm]', palette[5], true),
      normal: channel('Normal force', 'F_n [N]', palette[3], false),
      mu: channel('Effective friction', 'μ_eff [–]', palette[2], true),
      phi: channel('Solid fraction', 'φ [–]', palette[6], true),
    };
  },

  async show(id) {
    this.id = String(id);
    if (!this.plots) this.build();
    document.getElementById('run-twin-link').href = `#/twin/${id}`;
    const [series, steady] = await Promise.all([
      api(`/api/runs/${id}/series?max_points=3000`), api(`/api/runs/${id}/steady`)]);
    this.info = series.run;
    this.points = series.points || [];
    this.blocks = steady.blocks || [];
    this.draw();
  },

  // The time interval of each steady block: its points inside the steady strain window.
  steadyMask() {
    const windows = new Map();
    for (const b of this.blocks) {
      if (b.steady && b.steady.strain_window) windows.set(num(b.block), b.steady);
    }
    return this.points.map((p) => {
      const s = windows.get(num(p.block || 0));
      if (!s) return null;
      const strain = num(p.strain);
      return strain >= num(s.strain_window.from_strain) && strain <= num(s.strain_window.to_strain) ? s : null;
    });
  },

  draw() {
    const info = this.info || {};
    document.getElementById('run-title').textContent = `Run ${this.id}: ${info.name || info.file || ''}`;
    document.getElementById('run-state').textContent =
      `${stateName(info.state)}; ${this.points.length} points shown; ` +
      `${this.blocks.filter((b) => b.steady).length} steady blocks`;
    const t = this.points.map((p) => num(p.time_s));
    const mask = this.steadyMask();
    const channels = {
      torque: [(p) => 1e3 * num(p.torque_nm), null],
      gap: [(p) => 1e3 * num(p.gap_m), (s) => 1e3 * num(s.gap_m)],
      normal: [(p) => num(p.normal_force_n), null],
      mu: [(p) => num(p.mu_eff), (s) => num(s.mu_eff)],
      phi: [(p) => num(p.solid_fraction), (s) => num(s.solid_fraction)],
    };
    for (const [name, [value, mean]] of Object.entries(channels)) {
      const y = this.points.map(value).map((v) => (Number.isFinite(v) ? v : null));
      const inSteady = y.map((v, k) => (mask[k] ? v : null));
      // Each block's mean on its own: a gap where the next window starts.
      const means = mean ? [mask.map((s, k) => (s && (k === 0 || mask[k - 1] === s) ? mean(s) : null))] : [];
      this.plots[name].setData(t, [y, inSteady, ...means]);
    }
  },

  onEvent(topic, event) {
    if (this.id === null) return;
    if (event.run_sample && String(event.run_sample.run_id) === this.id) {
      const point = event.run_sample.point;
      const last = this.points[this.points.length - 1];
      if (!last || num(point.seq) > num(last.seq)) {
        this.points.push(point);
        this.scheduleDraw();
      }
    }
    if (event.run_steady && String(event.run_steady.steady.run_id) === this.id) {
      this.show(this.id);  // the block's steady state, and the points behind it in full
    }
  },

  scheduleDraw() {
    if (this.pending) return;
    this.pending = setTimeout(() => { this.pending = null; this.draw(); }, 250);
  },
};

// ---------------------------------------------------------------------------------------------
// The twin

// A series' group (its P* and liquid content) from the report's label, so that the experiment's
// points, the simulations' points and their fitted law share a colour.
const groupOf = (label) => label.replace(/^(experiment|simulation) /, '').replace(/ (points|\(fitted law\))$/, '')
  .replace(/^Mohr-Coulomb /, '');

const twin = {
  runId: null,

  build() {
    const plots = document.getElementById('twin-plots');
    plots.replaceChildren();
    this.plots = {
      mu_eff_vs_inertial_number: new ScatterPlot(plots, {
        title: 'Effective friction against inertial number, per P*', xLabel: 'inertial number I [–]',
        yLabel: 'μ_eff [–]', logX: true }),
      solid_fraction_vs_inertial_number: new ScatterPlot(plots, {
        title: 'Solid fraction against inertial number, per P*', xLabel: 'inertial number I [–]',
        yLabel: 'φ [–]', logX: true }),
      quasistatic_friction_vs_inverse_reduced_pressure: new ScatterPlot(plots, {
        title: 'Quasistatic friction μ_0 against 1/P*, Mohr-Coulomb (Eq. 9)', xLabel: '1/P* [–]',
        yLabel: 'μ_0 [–]', logX: false }),
    };
  },

  async show(runId) {
    if (!this.plots) this.build();
    const list = await runs.load();
    const select = document.getElementById('twin-run');
    select.replaceChildren(...list.map((r) => el('option', { value: String(r.id) }, `${r.id}: ${r.name || r.file}`)));
    this.runId = runId ? String(runId) : (list.length ? String(list[0].id) : null);
    select.value = this.runId || '';
    select.onchange = () => { location.hash = `#/twin/${select.value}`; };
    await this.refresh();
  },

  async refresh() {
    if (this.runId === null) {
      document.getElementById('twin-counts').textContent = 'No experiment run yet.';
      return;
    }
    const [figures, compared] = await Promise.all([
      api(`/api/twin/figures?run_id=${this.runId}`), api(`/api/comparisons?run_id=${this.runId}`)]);
    this.figures = figures;
    document.getElementById('twin-counts').textContent =
      `${figures.experiments} experiment steady states, ${figures.simulations} simulations of the same material, ` +
      `${figures.comparisons} comparisons`;
    const colours = new Map();
    const colourOf = (label) => {
      const group = groupOf(label);
      if (!colours.has(group)) colours.set(group, palette[colours.size % palette.length]);
      return colours.get(group);
    };
    for (const figure of figures.figures) {
      const plot = this.plots[figure.name];
      if (!plot) continue;
      plot.setSeries(figure.series.map((s) => ({ ...s, colour: colourOf(s.label) })));
    }
    this.showComparisons(compared.comparisons || []);
  },

  // The number of experiment points in the mu_eff(I) figure (the tests compare it with the run's
  // steady states).
  experimentPoints() {
    const figure = (this.figures?.figures || []).find((f) => f.name === 'mu_eff_vs_inertial_number');
    return (figure?.series || []).filter((s) => s.label.startsWith('experiment ')).reduce((n, s) => n + s.x.length, 0);
  },

  showComparisons(list) {
    const cell = (value, digits = 4) => el('td', { class: 'num', 'data-value': String(value ?? '') }, fmt(value, digits));
    const withError = (value, err) => el('td', { class: 'num', 'data-value': String(value) }, `${fmt(value)} ± ${fmt(err, 2)}`);
    document.querySelector('#comparisons-table tbody').replaceChildren(...list.map((c) => {
      const pStar = c.reduced_pressure === undefined || c.reduced_pressure === null ? 'dry' : fmt(c.reduced_pressure, 3);
      return el('tr', { 'data-comparison-id': String(c.comparison_id) },
        el('td', { title: c.block }, c.block.split(' / ').pop()), cell(c.inertial_number, 3), el('td', { class: 'num wide' }, pStar),
        withError(c.experiment.mu_eff, c.experiment.mu_eff_err), withError(c.simulation.mu_eff, c.simulation.mu_eff_err),
        el('td', { class: 'num z-mu', 'data-value': String(c.z_mu_eff) }, fmt(c.z_mu_eff, 3)),
        el('td', { class: 'num wide', 'data-value': String(c.experiment.solid_fraction) }, fmt(c.experiment.solid_fraction)),
        el('td', { class: 'num wide', 'data-value': String(c.simulation.solid_fraction) }, fmt(c.simulation.solid_fraction)),
        el('td', { class: 'num z-phi', 'data-value': String(c.z_solid_fraction) }, fmt(c.z_solid_fraction, 3)),
        el('td', { class: 'wide' }, `${c.simulation_source} (${c.method})`),
        el('td', { class: c.agrees ? 'agrees-yes' : 'agrees-no' }, c.agrees ? 'yes' : 'no'));
    }));
    document.getElementById('comparisons-empty').hidden = list.length > 0;
  },

  onEvent(topic, event) {
    if (this.runId === null) return;
    const mine = (event.comparison && String(event.comparison.run_id) === this.runId) ||
      (event.run_steady && String(event.run_steady.steady.run_id) === this.runId) ||
      event.job_done;  // a simulation's steady state joins the figures
    if (!mine || this.pending) return;
    this.pending = setTimeout(() => { this.pending = null; this.refresh(); }, 300);
  },
};

// ---------------------------------------------------------------------------------------------
// Views and wiring

const views = {
  jobs: () => jobs.load(),
  job: (id) => job.show(id),
  runs: () => runs.load(),
  run: (id) => run.show(id),
  twin: (id) => twin.show(id),
};

function route() {
  const [, name = 'jobs', id] = (location.hash || '#/jobs').split('/');
  const view = id && (name === 'jobs' || name === 'runs') ? name.slice(0, -1) : name;
  document.querySelectorAll('.view').forEach((v) => v.classList.toggle('current', v.id === `view-${view}`));
  document.querySelectorAll('nav a').forEach((a) => a.classList.toggle('current', a.dataset.view === name));
  job.id = view === 'job' ? String(id) : null;
  run.id = view === 'run' ? String(id) : null;
  if (view !== 'twin') twin.runId = null;
  const shown = (views[view] || views.jobs)(id);
  window.meniscus.view = view;
  window.meniscus.loaded = shown.then(() => view, (error) => { console.warn(error.message); return view; });
}

const live = new LiveEvents((logged) => {
  for (const part of [jobs, job, run, twin]) part.onEvent(logged.topic, logged.event);
  window.meniscus.events += 1;
}, () => route());

// For people at the console and for the browser tests.
window.meniscus = { live, jobs, job, run, twin, events: 0, view: null, loaded: Promise.resolve(null) };

window.addEventListener('hashchange', route);
// Jobs enter the queue without an event: the list is looked at again now and then.
setInterval(() => { if (window.meniscus.view === 'jobs') jobs.load(); }, 3000);
live.connect();  // its hello routes the first view
