// Experiments pages: the list of experiments (#/experiments) and one
// experiment (#/experiments/ID): its progress while it runs (GET
// /experiments/{id} polled every two seconds until it is over and none of
// its games runs), per-arm histograms of the studied team's goal
// differential, the report's statistics tables (per arm and between arms),
// every game linked to its match, the CSV download and a Stop button. What a person may click (Stop, links) is built once and then
// updated in place, so a refresh never detaches it under the click.

import { scoped } from './api.js';
import { histogram_chart } from './charts.js';
import { el, replace } from './dom.js';
import { show_error } from './errors.js';
import * as fmt from './format.js';
import * as stats from './experiment_stats.js';
import { kStatusClass } from './palette.js';

const kPollMs = 2000;
const kPageSize = 50;
const kStateClass = { ...kStatusClass, pending: 'st-pending' };

const status_class = (status) => `status ${kStateClass[status] || ''}`;

function table(caption, headers, rows, attrs = {}) {
  return el('table', attrs, el('caption', {}, caption),
    el('thead', {}, el('tr', {}, headers.map((h) => el('th', { scope: 'col' }, h)))),
    el('tbody', {}, rows));
}

// kPlans: the ready-made plans the manager knows (docs/experiments.md); the
// plan field suggests them and the manager refuses any other name.
const kPlans = ['aa', 'thesis-ch5', 'robustness'];

// start_form(api) POSTs a ready-made plan with the overrides filled in
// (empty = the plan's own) and opens the new experiment; the API's field
// errors are shown next to their fields. Built once: the list's refresh
// does not touch it.
function start_form(api) {
  const slots = {};
  const controls = {};
  const row = (name, label, control, hint) => {
    control.id = `xp-${name}`;
    control.dataset.field = name;
    controls[name] = control;
    slots[name] = el('span', { class: 'field-error', id: `xp-${name}-err`, 'data-error-for': name });
    control.setAttribute('aria-describedby', `xp-${name}-err xp-${name}-hint`);
    return el('div', { class: 'field' }, el('label', { for: control.id }, label), control,
      el('span', { class: 'hint', id: `xp-${name}-hint` }, hint), slots[name]);
  };
  const number = (attrs) => el('input', { type: 'number', inputmode: 'numeric', ...attrs });
  const form_errors = el('ul', { class: 'form-errors', 'aria-live': 'polite', tabindex: -1 });
  const submit = el('button', { type: 'submit', class: 'primary' }, 'Start experiment');
  const form = el('form', { class: 'start experiment-start', novalidate: true, 'aria-labelledby': 'xp-start-title',
    on: { submit: async (event) => {
      event.preventDefault();
      for (const slot of Object.values(slots)) slot.textContent = '';
      for (const control of Object.values(controls)) control.removeAttribute('aria-invalid');
      form_errors.replaceChildren();
      const body = { plan: controls.plan.value.trim() };
      for (const name of ['games', 'half_time', 'parallel', 'seed']) {
        if (controls[name].value !== '') body[name] = Number(controls[name].value);
      }
      submit.disabled = true;
      try {
        const made = await api.post('/experiments', body);
        location.hash = `#/experiments/${made.id}`;
      } catch (error) {
        if (!error.details?.length) {
          show_error('Starting an experiment', error);
          return;
        }
        let first = null;
        for (const detail of error.details) {
          const name = (detail.field || '').split('.')[0];
          if (slots[name]) {
            slots[name].textContent = slots[name].textContent ? `${slots[name].textContent}; ${detail.message}` : detail.message;
            controls[name].setAttribute('aria-invalid', 'true');
            first = first || controls[name];
          } else {
            form_errors.append(el('li', {}, `${detail.field || 'request'}: ${detail.message}`));
          }
        }
        (first || form_errors).focus();
      } finally {
        submit.disabled = false;
      }
    } } },
  el('fieldset', {}, el('legend', { id: 'xp-start-title' }, 'Start an experiment'),
    row('plan', 'Plan', el('input', { list: 'xp-plans', value: 'aa', autocomplete: 'off', required: true }),
      `a ready-made plan: ${kPlans.join(', ')}`),
    el('datalist', { id: 'xp-plans' }, kPlans.map((p) => el('option', { value: p }))),
    row('games', 'Games per arm', number({ min: 1, max: 1000 }), 'empty: the plan\'s (30)'),
    row('half_time', 'Half time (s)', number({ min: 1, max: 3600 }), 'empty: the plan\'s (300 s)'),
    row('parallel', 'At a time', number({ min: 1, max: 16 }), 'empty: half the cores'),
    row('seed', 'Seed', number({ min: 0, max: 2147483647 }), 'empty: chosen; every game\'s seed derives from it'),
    form_errors, el('div', { class: 'actions' }, submit)));
  return form;
}

// The list of experiments, newest first, refreshed while the page is open,
// and the form that starts one.
function mount_list(main) {
  const api = scoped();
  let last = '';
  let busy = false;
  const host = el('div', { class: 'table-host' });

  function render(page) {
    if (page.items.length === 0) {
      replace(host, el('p', { class: 'empty' }, 'No experiment yet. Start one below, with ',
        el('code', {}, 'hamrctl experiment run --plan aa'), ', or POST /api/v1/experiments with a plan document.'));
      return;
    }
    replace(host, table(`${page.total} experiments`,
      ['Experiment', 'Name', 'Status', 'Progress', 'Studied', 'Created', 'Ended'],
      page.items.map((x) => el('tr', { dataset: { experiment: x.id, status: x.status } },
        el('th', { scope: 'row' }, el('a', { href: `#/experiments/${x.id}` }, `#${x.id}`)),
        el('td', {}, x.name),
        el('td', {}, el('span', { class: status_class(x.status) }, x.status),
          x.error ? el('span', { class: 'why', text: ` ${x.error}` }) : null),
        el('td', {}, stats.progress_text(x.progress)),
        el('td', {}, x.studied),
        el('td', {}, fmt.when(x.created_at)),
        el('td', {}, fmt.when(x.ended_at)))),
      { class: 'experiments' }));
  }

  async function refresh() {
    if (busy) return;
    busy = true;
    try {
      const page = await api.get('/experiments', { limit: kPageSize });
      const text = JSON.stringify(page);
      if (text !== last) {
        last = text;
        render(page);
      }
    } catch (error) {
      show_error('Listing experiments', error);
    } finally {
      busy = false;
    }
  }

  replace(main, el('h2', {}, 'Experiments'), host, start_form(api));
  refresh();
  const timer = setInterval(() => { if (!document.hidden) refresh(); }, kPollMs);
  return () => {
    clearInterval(timer);
    api.abort();
  };
}

// One experiment's games, a row per game created once and updated in place.
class GamesTable {
  constructor() {
    this.rows_ = new Map();
    this.body_ = el('tbody', {});
    this.node = el('table', { class: 'games' }, el('caption', {}, 'Games (the studied team\'s view)'),
      el('thead', {}, el('tr', {}, ['Arm', 'Game', 'Seed', 'Studied side', 'State', 'Score', 'Goal diff', 'Cycles', 'Match']
        .map((h) => el('th', { scope: 'col' }, h)))),
      this.body_);
  }

  update(games) {
    for (const g of games) {
      const key = `${g.arm}-${g.game}`;
      let row = this.rows_.get(key);
      if (!row) {
        row = { tr: el('tr', { dataset: { game: key } }), cells: {} };
        for (const name of ['arm', 'game', 'seed', 'side', 'state', 'score', 'diff', 'cycles', 'match']) {
          row.cells[name] = el(name === 'arm' ? 'th' : 'td', name === 'arm' ? { scope: 'row' } : {});
          row.tr.append(row.cells[name]);
        }
        row.link = el('a', {});
        row.cells.match.append(row.link);
        this.rows_.set(key, row);
        this.body_.append(row.tr);
      }
      const c = row.cells;
      c.arm.textContent = g.arm_name;
      c.game.textContent = String(g.game);
      c.seed.textContent = String(g.seed);
      c.side.textContent = g.studied_side;
      c.state.replaceChildren(el('span', { class: status_class(g.state) }, g.state));
      row.tr.dataset.state = g.state;
      c.score.textContent = g.studied_score === null || g.studied_score === undefined
        ? '—' : `${g.studied_score} – ${g.opponent_score}`;
      c.diff.textContent = g.goal_diff ?? '—';
      c.cycles.textContent = g.cycles ?? '—';
      if (g.match) {
        const href = `#/matches/${g.match}`;
        if (row.link.getAttribute('href') !== href) {
          row.link.setAttribute('href', href);
          row.link.dataset.match = g.match;
          row.link.textContent = `#${g.match}${g.attempts > 1 ? ` (attempt ${g.attempts})` : ''}`;
        }
      }
    }
  }
}

// undefined_note(errors) "sd: too few values · …": why the report left a
// statistic null (its `errors` object), '' when every one is defined.
function undefined_note(errors) {
  return Object.entries(errors || {}).map(([name, e]) => `${name}: ${e.message || e.code}`).join(' · ');
}

function arms_table(report) {
  return table('Per arm: goal differential of the studied team', ['Arm', 'n', 'Mean', 'SD', 'SE', '95% t interval',
    'Bootstrap 95%', 'χ² (eq. 5.1)', 'χ² bins: observed of expected', 'Normal? (χ² ≤ 5)', 'Shapiro–Wilk W', 'W p', 'Undefined because'],
  report.arms.map((a) => el('tr', { dataset: { arm: a.name } },
    el('th', { scope: 'row' }, a.name),
    el('td', { class: 'num' }, String(a.n)),
    el('td', { class: 'num' }, stats.fixed(a.mean)),
    el('td', { class: 'num' }, stats.fixed(a.sd)),
    el('td', { class: 'num' }, stats.fixed(a.se, 3)),
    el('td', { class: 'num' }, stats.interval(a.ci95)),
    el('td', { class: 'num' }, stats.interval(a.bootstrap)),
    el('td', { class: 'num' }, stats.fixed(a.chi2?.statistic, 3)),
    el('td', { class: 'bins' }, stats.chi2_bins(a.chi2)),
    el('td', {}, a.chi2?.statistic === null || a.chi2?.statistic === undefined ? '—' : (a.chi2.reject ? 'rejected' : 'not rejected')),
    el('td', { class: 'num' }, stats.fixed(a.shapiro_wilk?.w, 3)),
    el('td', { class: 'num' }, stats.p_value(a.shapiro_wilk?.p)),
    el('td', { class: 'why' }, undefined_note(a.errors)))),
  { class: 'report-arms' });
}

function comparisons_table(report) {
  if (report.comparisons.length === 0) {
    return el('p', { class: 'empty' }, 'One arm: no comparison between arms.');
  }
  return table('Between arms (second vs first; z of eq. 5.3 with x = the second arm\'s mean, μ and σ the first\'s)',
    ['First', 'Second', 'z', 'x', 'μ', 'σ', 'z significant', 'Welch t', 'df', 'p', 'p (Holm)',
      'Mann–Whitney U', 'p (exact without ties)', 'p (Holm)', 'Cohen\'s d', 'Undefined because'],
    report.comparisons.map((c) => el('tr', { dataset: { first: c.first, second: c.second } },
      el('th', { scope: 'row' }, c.first),
      el('td', {}, c.second),
      el('td', { class: 'num' }, stats.fixed(c.z?.z)),
      el('td', { class: 'num' }, stats.fixed(c.z?.x)),
      el('td', { class: 'num' }, stats.fixed(c.z?.mu)),
      el('td', { class: 'num' }, stats.fixed(c.z?.sigma)),
      el('td', {}, c.z?.significant === null || c.z?.significant === undefined ? '—' : (c.z.significant ? 'yes' : 'no')),
      el('td', { class: 'num' }, stats.fixed(c.welch?.t)),
      el('td', { class: 'num' }, stats.fixed(c.welch?.df, 1)),
      el('td', { class: 'num' }, stats.p_value(c.welch?.p)),
      el('td', { class: 'num' }, stats.p_value(c.welch?.p_holm)),
      el('td', { class: 'num' }, stats.fixed(c.mann_whitney?.u, 1)),
      el('td', { class: 'num' }, stats.p_value(c.mann_whitney?.p_exact ?? c.mann_whitney?.p)),
      el('td', { class: 'num' }, stats.p_value(c.mann_whitney?.p_holm)),
      el('td', { class: 'num' }, stats.fixed(c.cohens_d)),
      el('td', { class: 'why' }, undefined_note(c.errors)))),
    { class: 'report-comparisons' });
}

// kills_table(report) the report's `by_kills` (robustness plans): per studied
// architecture and k robots killed, the pooled arms' games; null when no arm
// kills.
function kills_table(report) {
  const rows = report.by_kills || [];
  if (rows.length === 0) return null;
  return table('Robustness: per k robots of the studied team killed (the arms pooled per architecture and k; ' +
    're-award delay from a holder\'s death to the re-award)',
  ['Architecture', 'k killed', 'Arms', 'n', 'Mean goal differential', 'Task completion',
    'Median re-award delay (cycles)', 'Kills not re-awarded', 'Studied messages a game (sent / heard / blocked)'],
  rows.map((r) => el('tr', { dataset: { architecture: r.architecture, k: String(r.k) } },
    el('th', { scope: 'row' }, r.architecture),
    el('td', { class: 'num' }, String(r.k)),
    el('td', {}, (r.arms || []).join(', ')),
    el('td', { class: 'num' }, String(r.n)),
    el('td', { class: 'num' }, stats.fixed(r.mean_goal_diff)),
    el('td', { class: 'num' }, stats.fixed(r.task_completion)),
    el('td', { class: 'num' }, stats.fixed(r.median_reaward_cycles, 1)),
    el('td', { class: 'num' }, r.kills_not_reawarded === null || r.kills_not_reawarded === undefined
      ? '—' : String(r.kills_not_reawarded)),
    el('td', { class: 'num messages' }, r.studied_messages_per_game
      ? ['sent', 'heard', 'blocked'].map((k) => stats.fixed(r.studied_messages_per_game[k], 0)).join(' / ') : '—'))),
  { class: 'report-kills' });
}

// histograms(report, samples) one histogram per arm over a shared range and
// count scale.
function histograms(report, samples) {
  const range = stats.histogram_range(samples);
  const binned = samples.map((values) => stats.histogram(values, range));
  const y_max = Math.max(1, ...binned.flat().map((b) => b.count));
  return el('div', { class: 'histograms' }, report.arms.map((a, i) => el('div', { dataset: { arm: a.name } },
    histogram_chart({ title: `${a.name}: goal differential, ${a.n} games`, bins: binned[i] || [],
      mean: a.mean ?? null, x_label: 'goal differential (studied − opponent)', y_max }))));
}

// One experiment: progress, games, report.
function mount_experiment(main, id) {
  const api = scoped();
  let timer = null;
  let busy = false;
  let report_key = '';
  let experiment = null;

  const title = el('h2', {}, `Experiment #${id}`);
  const status = el('span', { class: 'status' }, '…');
  const stop_button = el('button', { type: 'button', class: 'danger', id: 'stop-experiment', disabled: true,
    on: { click: () => stop() } }, 'Stop');
  // The report files: fetched through the API client (so the token flow
  // applies), then saved.
  const report_link = (file, type, label) => el('a', { href: `/api/v1/experiments/${id}/${file}`,
    dataset: { report: file },
    on: { click: (event) => {
      event.preventDefault();
      save_report(file, type).catch((error) => show_error(`Downloading experiment #${id}'s ${file}`, error));
    } } }, label);
  const csv_link = report_link('report.csv', 'text/csv', 'report.csv (one row per game)');
  const html_link = report_link('report.html', 'text/html', 'report.html (tables and histograms, one page)');
  const bar = el('progress', { id: 'experiment-progress', max: 1, value: 0, 'aria-label': 'Games over',
    'aria-describedby': 'experiment-progress-text' });
  const progress_line = el('p', { class: 'progress', 'aria-live': 'polite', id: 'experiment-progress-text' }, 'Loading…');
  const facts = el('dl', { class: 'facts' });
  const notice = el('p', { class: 'notice', 'aria-live': 'polite' });
  const histogram_host = el('section', { 'aria-labelledby': 'hist-title' }, el('h3', { id: 'hist-title' }, 'Histograms'));
  const report_host = el('section', { 'aria-labelledby': 'report-title' }, el('h3', { id: 'report-title' }, 'Statistics'),
    el('p', { class: 'empty' }, 'Loading…'));
  const games = new GamesTable();

  async function save_report(file, type) {
    const text = await api.get_text(`/experiments/${id}/${file}`, {}, type);
    const link = el('a', { href: URL.createObjectURL(new Blob([text], { type })),
      download: `experiment-${id}.${file.split('.').pop()}` });
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 10000);
  }

  async function stop() {
    stop_button.disabled = true;
    try {
      await api.post(`/experiments/${id}/stop`);
      notice.textContent = 'Stopping: running games are stopped, finished ones kept.';
    } catch (error) {
      show_error(`Stopping experiment #${id}`, error);
    }
    refresh();
  }

  function render(x) {
    title.textContent = `Experiment #${x.id} ${x.name}`;
    status.textContent = x.status;
    status.className = status_class(x.status);
    stop_button.disabled = x.status !== 'running';
    const p = x.progress || {};
    bar.max = Math.max(1, p.games ?? 0);
    bar.value = stats.done_count(p);
    progress_line.textContent = stats.progress_text(p);
    progress_line.dataset.finished = p.finished ?? 0;
    progress_line.dataset.running = p.running ?? 0;
    progress_line.dataset.games = p.games ?? 0;
    replace(facts,
      el('dt', {}, 'Studied team'), el('dd', {}, x.studied),
      el('dt', {}, 'Seed'), el('dd', {}, String(x.seed)),
      el('dt', {}, 'Sides'), el('dd', {}, x.sides),
      el('dt', {}, 'Parallel'), el('dd', {}, String(x.parallel)),
      el('dt', {}, 'Arms'), el('dd', {}, (x.plan?.arms || []).map((a) => `${a.name} (${a.games})`).join(', ')),
      el('dt', {}, 'Created'), el('dd', {}, fmt.when(x.created_at)),
      el('dt', {}, 'Ended'), el('dd', {}, fmt.when(x.ended_at)),
      x.error ? [el('dt', {}, 'Error'), el('dd', {}, x.error)] : null);
    games.update(x.games || []);
  }

  // The report is asked again only when the set of finished games changed.
  async function refresh_report(x) {
    const key = `${x.status}:${x.progress?.finished ?? 0}`;
    if (key === report_key) return;
    const report = await api.get(`/experiments/${id}/report`);
    report_key = key;
    const samples = stats.arm_samples(x.games, report.arms.length);
    replace(histogram_host, el('h3', { id: 'hist-title' }, 'Histograms of the goal differential'), histograms(report, samples));
    replace(report_host, el('h3', { id: 'report-title' }, 'Statistics'), arms_table(report), comparisons_table(report),
      kills_table(report));
    report_host.dataset.finished = x.progress?.finished ?? 0;
  }

  async function refresh() {
    if (busy) return;
    busy = true;
    try {
      experiment = await api.get(`/experiments/${id}`);
      render(experiment);
      await refresh_report(experiment);
      // A stopped experiment's games stop after its status: poll until none runs.
      if (experiment.status !== 'running' && !experiment.progress?.running) clearInterval(timer);
    } catch (error) {
      show_error(`Reading experiment #${id}`, error);
    } finally {
      busy = false;
    }
  }

  replace(main,
    el('div', { class: 'live-head' }, title, status, stop_button),
    el('div', { class: 'experiment-progress' }, bar, progress_line),
    notice, facts,
    el('ul', { class: 'csv-links' }, el('li', {}, csv_link), el('li', {}, html_link)),
    histogram_host, report_host,
    el('section', { 'aria-labelledby': 'games-title' }, el('h3', { id: 'games-title' }, 'Games'),
      el('div', { class: 'table-host games-host' }, games.node)));
  refresh();
  timer = setInterval(() => { if (!document.hidden) refresh(); }, kPollMs);
  return () => {
    clearInterval(timer);
    api.abort();
  };
}

// mount(main, [id]) shows the list, or one experiment when an id is given.
export function mount(main, [id_text]) {
  return id_text ? mount_experiment(main, Number(id_text)) : mount_list(main);
}
