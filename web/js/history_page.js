// History of one match from the stored data: summary (score, cycles, task
// counts, kills and time to re-award, telemetry stored/dropped), the events
// timeline and list, tasks with time-to-award and time-to-complete, the
// messages per layer, and CSV downloads of the history kinds.

import { scoped } from './api.js';
import { traffic_chart } from './charts.js';
import * as plots from './history_plots.js';
import { auction_timeline_chart, task_rows, timeline_csv } from './auction_timeline.js';
import { el, replace, svg } from './dom.js';
import { experiment_link } from './experiment_link.js';
import { show_error } from './errors.js';
import * as fmt from './format.js';
import { kOkabeIto, kStatusClass, kTeamColor } from './palette.js';
import { history_task_table } from './task_table.js';

const kEventPage = 50;
const kCsvPage = 1000;
const kCsvKinds = ['utilities', 'bids', 'awards', 'messages', 'events'];
const kTimelineKinds = {
  goal: { color: kOkabeIto.green, shape: 'diamond' },
  play_mode: { color: kOkabeIto.sky_blue, shape: 'tick' },
  robot_killed: { color: kOkabeIto.vermillion, shape: 'cross' },
  robot_exited: { color: kOkabeIto.purple, shape: 'cross' },
  robot_restarted: { color: kOkabeIto.blue, shape: 'circle' },
  robot_started: { color: kOkabeIto.blue, shape: 'tick' },
};

function facts(rows) {
  return el('dl', { class: 'facts' }, rows.map(([k, v]) => [el('dt', {}, k), el('dd', {}, v)]));
}

// timeline_lanes(events, team_name) → the timeline's lanes, one per event
// kind, goals one lane per team: [{label, style, events}].
function timeline_lanes(events, team_name) {
  const lanes = [];
  for (const [kind, style] of Object.entries(kTimelineKinds)) {
    const of_kind = events.filter((e) => e.kind === kind);
    if (kind !== 'goal') {
      if (of_kind.length) lanes.push({ label: kind.replace('_', ' '), style, events: of_kind });
      continue;
    }
    for (const side of ['left', 'right']) {
      const goals = of_kind.filter((e) => e.data?.side === side);
      if (goals.length) {
        lanes.push({ label: `goals, ${team_name(side)}`, style: { ...style, color: kTeamColor[side] }, events: goals });
      }
    }
  }
  return lanes;
}

// timeline(events, cycles, team_name) draws one lane per event kind (goals
// one per team) along the match's cycles, each event a mark with its
// description as tooltip.
function timeline(events, cycles, team_name) {
  const lanes = timeline_lanes(events, team_name);
  const width = 900;
  const lane = 22;
  const left = 150;
  const height = lanes.length * lane + 30;
  const end = Math.max(1, cycles, ...events.map((e) => e.cycle));
  const sx = (c) => left + (c / end) * (width - left - 10);
  if (!lanes.length) return el('p', { class: 'empty' }, 'No goal, play mode or process event recorded.');
  const marks = [];
  lanes.forEach(({ label, style, events: lane_events }, i) => {
    const y = 10 + i * lane + lane / 2;
    const short = label.length > 22 ? `${label.slice(0, 21)}…` : label;
    marks.push(svg('text', { x: left - 8, y: y + 4, 'text-anchor': 'end', class: 'label', text: short }));
    marks.push(svg('line', { x1: left, y1: y, x2: width - 10, y2: y, class: 'lane' }));
    for (const e of lane_events) {
      const x = sx(e.cycle);
      const tip = svg('title', { text: `cycle ${e.cycle}${e.robot ? ` ${e.robot}` : ''}: ${fmt.event_text(e, team_name)}` });
      let shape;
      if (style.shape === 'diamond') shape = svg('path', { d: `M${x} ${y - 6}L${x + 6} ${y}L${x} ${y + 6}L${x - 6} ${y}Z`, fill: style.color }, tip);
      else if (style.shape === 'cross') shape = svg('path', { d: `M${x - 5} ${y - 5}L${x + 5} ${y + 5}M${x + 5} ${y - 5}L${x - 5} ${y + 5}`, stroke: style.color, 'stroke-width': 2.5 }, tip);
      else if (style.shape === 'circle') shape = svg('circle', { cx: x, cy: y, r: 5, fill: style.color }, tip);
      else shape = svg('line', { x1: x, y1: y - 7, x2: x, y2: y + 7, stroke: style.color, 'stroke-width': 2 }, tip);
      shape.setAttribute('data-lane', label);
      marks.push(shape);
    }
  });
  marks.push(svg('text', { x: left, y: height - 4, class: 'tick', text: '0' }));
  marks.push(svg('text', { x: width - 10, y: height - 4, 'text-anchor': 'end', class: 'tick', text: `${end} cycles` }));
  return svg('svg', { viewBox: `0 0 ${width} ${height}`, class: 'timeline', role: 'img',
    'aria-label': `Events timeline over ${end} cycles; the table below lists the same events` }, marks);
}

// download_csv(api, match, kind, status) fetches every page of a history
// kind as CSV (pages of 1000 rows; the header row kept once), saves it, and
// tells its progress in the `status` element.
async function download_csv(api, match, kind, status) {
  status.textContent = `Preparing ${kind}.csv…`;
  const head = await api.get(`/matches/${match}/${kind}`, { limit: 1 });
  const parts = [];
  for (let offset = 0; offset < Math.max(1, head.total); offset += kCsvPage) {
    const text = await api.get_text(`/matches/${match}/${kind}`, { format: 'csv', limit: kCsvPage, offset }, 'text/csv');
    parts.push(offset === 0 ? text : text.slice(text.indexOf('\n') + 1));
    status.textContent = `Preparing ${kind}.csv… ${Math.min(head.total, offset + kCsvPage)} of ${head.total} rows`;
  }
  const blob = new Blob(parts, { type: 'text/csv' });
  const link = el('a', { href: URL.createObjectURL(blob), download: `match-${match}-${kind}.csv` });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
  status.textContent = `Saved match-${match}-${kind}.csv (${head.total} rows).`;
}

// all_rows(api, match, kind, query) reads every page of a history list
// (1000 rows each, at most kPlotPages pages) for the auction timeline.
const kPlotPages = 200;
// The auction timeline draws at most this many tasks (a detail call each).
const kTimelineTasks = 100;
async function all_rows(api, match, kind, query = {}) {
  const head = await api.get(`/matches/${match}/${kind}`, { ...query, limit: 1000 });
  const offsets = [];
  for (let offset = 1000; offset < head.total && offsets.length < kPlotPages - 1; offset += 1000) offsets.push(offset);
  const rest = await Promise.all(offsets.map((offset) => api.get(`/matches/${match}/${kind}`, { ...query, limit: 1000, offset })));
  return [head, ...rest].flatMap((page) => page.items);
}

export function mount(main, [id_text]) {
  const api = scoped();
  const match_id = Number(id_text);
  const title = el('h2', {}, `History of match #${match_id}`);
  const summary_host = el('section', { 'aria-labelledby': 'sum-title' }, el('h3', { id: 'sum-title' }, 'Summary'), el('p', {}, 'Loading…'));
  const timeline_host = el('div', {});
  const events_host = el('div', { class: 'table-host events-host' });
  const tasks_host = el('div', { class: 'table-host' });
  const traffic_host = el('div', {});
  const plot_robot = el('select', { id: 'plot-robot' });
  const utility_plot_host = el('div', { class: 'plot', id: 'utility-plot' }, el('p', {}, 'Loading…'));
  const stamina_plot_host = el('div', { class: 'plot', id: 'stamina-plot' }, el('p', {}, 'Loading…'));
  const messages_plot_host = el('div', { class: 'plot', id: 'messages-plot' }, el('p', {}, 'Loading…'));
  const auction_plot_host = el('div', { class: 'plot', id: 'auction-plot' }, el('p', {}, 'Loading…'));
  const csv_status = el('p', { class: 'notice', 'aria-live': 'polite' });
  const event_filter = { kind: el('input', { id: 'ev-kind', placeholder: 'e.g. goal' }),
    robot: el('input', { id: 'ev-robot', placeholder: 'e.g. left-4' }) };
  let event_offset = 0;
  let match = null;

  const names = () => ({ left: match?.left?.name || 'left', right: match?.right?.name || 'right' });

  const csv_links = el('ul', { class: 'csv-links' }, kCsvKinds.map((kind) => el('li', {},
    el('a', { href: `/api/v1/matches/${match_id}/${kind}?format=csv&limit=${kCsvPage}`, 'data-csv': kind,
      on: { click: (event) => {
        event.preventDefault();
        download_csv(api, match_id, kind, csv_status).catch((error) => {
          csv_status.textContent = '';
          show_error(`Downloading ${kind}.csv`, error);
        });
      } } }, `${kind}.csv`))));

  replace(main, title,
    el('p', {}, el('a', { href: `#/matches/${match_id}` }, 'Live view'), ' · ', el('a', { href: '#/matches' }, 'All matches'),
      ' · ', el('a', { href: `/api/v1/matches/${match_id}/log.rcg`, download: `match-${match_id}.rcg`, 'data-log': 'rcg' },
        'Game log (RCG, for rcssmonitor or soccerwindow2)')),
    summary_host,
    el('section', { 'aria-labelledby': 'tl-title' }, el('h3', { id: 'tl-title' }, 'Events'), timeline_host,
      el('form', { class: 'filters', 'aria-label': 'Filter events', on: { submit: (e) => { e.preventDefault(); event_offset = 0; load_events(); } } },
        el('label', { for: 'ev-kind' }, 'Kind'), event_filter.kind,
        el('label', { for: 'ev-robot' }, 'Robot'), event_filter.robot,
        el('button', { type: 'submit' }, 'Apply')),
      events_host),
    el('section', { 'aria-labelledby': 'tasks-title' }, el('h3', { id: 'tasks-title' }, 'Tasks'), tasks_host),
    el('section', { 'aria-labelledby': 'msg-title' }, el('h3', { id: 'msg-title' }, 'Messages per layer'), traffic_host),
    el('section', { 'aria-labelledby': 'plots-title' }, el('h3', { id: 'plots-title' }, 'Over the match'),
      el('div', { class: 'row' }, el('label', { for: 'plot-robot' }, 'Robot (utility and stamina)'), plot_robot),
      utility_plot_host, stamina_plot_host, messages_plot_host, auction_plot_host),
    el('section', { 'aria-labelledby': 'csv-title' }, el('h3', { id: 'csv-title' }, 'Download as CSV'), csv_links, csv_status));

  // render_summary(m, s) shows the match m; s (the /summary answer) may be
  // null while it loads.
  function render_summary(m, s) {
    const team = (side) => `${m[side]?.name ?? side} (${m[side]?.architecture ?? '?'})`;
    const head = el('p', { class: 'final', 'data-status': m.status },
      el('span', { class: `status ${kStatusClass[m.status] || ''}` }, m.status), ' ',
      `${team('left')} ${s?.score?.left ?? m.left?.score ?? 0} – ${s?.score?.right ?? m.right?.score ?? 0} ${team('right')}`,
      m.experiment ? [' · ', experiment_link(m)] : null);
    if (!s) {
      replace(summary_host, el('h3', { id: 'sum-title' }, 'Summary'), head, el('p', {}, 'Loading the summary…'));
      return;
    }
    const t = s.tasks || {};
    replace(summary_host, el('h3', { id: 'sum-title' }, 'Summary'), head,
      facts([
        ['Length', fmt.cycle_span(s.cycles)],
        ['Started', fmt.when(m.started_at)], ['Ended', fmt.when(m.ended_at)],
        ['Seed', m.config?.server?.seed !== undefined ? String(m.config.server.seed) : 'none (the server takes no seed)'],
        ['Error', m.error || 'none'],
        ['Tasks', `${t.injected ?? 0} injected, ${t.completed ?? 0} completed, ${t.failed ?? 0} failed, ${t.expired ?? 0} expired, ${t.cancelled ?? 0} cancelled`],
        ['Telemetry', `${s.telemetry?.stored ?? 0} events stored, ${s.telemetry?.dropped ?? 0} dropped`],
      ]),
      el('h4', {}, 'Kills'),
      (s.kills || []).length ? el('table', {},
        el('thead', {}, el('tr', {}, ['Robot', 'Cycle', 'Tasks held', 'Re-awarded after'].map((h) => el('th', { scope: 'col' }, h)))),
        el('tbody', {}, s.kills.map((k) => el('tr', {},
          el('th', { scope: 'row' }, k.robot), el('td', { class: 'num' }, fmt.cycles(k.cycle)),
          el('td', {}, (k.tasks || []).map((x) => `#${x}`).join(', ') || 'none'),
          el('td', { class: 'num' }, k.reawarded_after_cycles === null || k.reawarded_after_cycles === undefined
            ? 'not re-awarded' : fmt.cycle_span(k.reawarded_after_cycles))))))
        : el('p', { class: 'empty' }, 'No robot was killed.'));
    replace(traffic_host, traffic_chart(s.messages, names()));
  }

  function render_tasks(items) {
    replace(tasks_host, items.length
      ? history_task_table(items, { team_name: (side) => names()[side] || side })
      : el('p', { class: 'empty' }, 'No task was injected.'));
  }

  async function load_events() {
    try {
      const page = await api.get(`/matches/${match_id}/events`, { kind: event_filter.kind.value.trim(),
        robot: event_filter.robot.value.trim(), limit: kEventPage, offset: event_offset });
      const end = Math.min(page.offset + page.items.length, page.total);
      replace(events_host,
        page.items.length ? el('table', { class: 'events' },
          el('caption', {}, `Events ${page.total ? page.offset + 1 : 0}–${end} of ${page.total}`),
          el('thead', {}, el('tr', {}, ['Cycle', 'Robot', 'Kind', 'What'].map((h) => el('th', { scope: 'col' }, h)))),
          el('tbody', {}, page.items.map((e) => el('tr', { 'data-kind': e.kind },
            el('td', { class: 'num' }, String(e.cycle)), el('td', {}, e.robot ?? '—'), el('td', {}, e.kind),
            el('td', {}, fmt.event_text(e, (side) => names()[side] || side))))))
          : el('p', { class: 'empty' }, 'No event matches.'),
        el('div', { class: 'pager' },
          el('button', { type: 'button', disabled: event_offset === 0,
            on: { click: () => { event_offset = Math.max(0, event_offset - kEventPage); load_events(); } } }, '← Earlier'),
          el('button', { type: 'button', disabled: end >= page.total,
            on: { click: () => { event_offset += kEventPage; load_events(); } } }, 'Later →')));
    } catch (error) {
      show_error('Loading events', error);
    }
  }

  // load() shows the match as soon as it is read, then the summary, tasks
  // and timeline as each arrives (the summary of a long match takes longest).
  async function load() {
    try {
      match = await api.get(`/matches/${match_id}`);
    } catch (error) {
      show_error(`Loading match #${match_id}`, error);
      return;
    }
    title.textContent = `History of match #${match.id}: ${match.left?.name} vs ${match.right?.name}`;
    render_summary(match, null);
    api.get(`/matches/${match_id}/summary`).then((s) => render_summary(match, s))
      .catch((error) => show_error('Loading the summary', error));
    api.get(`/matches/${match_id}/tasks`, { limit: 1000 }).then((tasks) => render_tasks(tasks.items))
      .catch((error) => show_error('Loading tasks', error));
    try {
      const kinds = Object.keys(kTimelineKinds);
      const lists = await Promise.all(kinds.map((kind) => api.get(`/matches/${match_id}/events`, { kind, limit: 1000 })));
      replace(timeline_host, timeline(lists.flatMap((l) => l.items), match.cycle ?? 0, (side) => names()[side] || side));
    } catch (error) {
      show_error('Loading the events timeline', error);
    }
  }

  // ---- plots: built when their data arrive, the utility and stamina plots
  // again when another robot is picked.
  let utility_items = null;
  let stamina_frames = null;
  function render_robot_plots() {
    const robot = plot_robot.value;
    const side = robot.split('-')[0];
    if (utility_items) {
      const band = plots.utility_band(utility_items, robot);
      const figure = plots.band_chart({ title: `Best utility of ${robot} against the band of ${names()[side]}'s robots`,
        points: plots.band_points(band), robot, y_label: 'utility', band_label: 'team: lowest to highest best utility',
        kind: 'utility-band' });
      replace(utility_plot_host, figure, plots.save_links(figure, `match-${match_id}-utility-${robot}`, plots.utility_csv(band)));
    }
    if (stamina_frames) {
      const figure = plots.band_chart({ title: `Stamina of ${robot} against the band of ${names()[side]}'s robots`,
        points: plots.stamina_band(stamina_frames, robot), robot, y_label: 'stamina',
        band_label: 'team: lowest to highest stamina', kind: 'stamina-band' });
      replace(stamina_plot_host, figure,
        plots.save_links(figure, `match-${match_id}-stamina`, plots.stamina_csv(stamina_frames)));
    }
  }
  plot_robot.addEventListener('change', render_robot_plots);

  async function load_plots() {
    const players = (side) => match?.config?.[side]?.players ?? 11;
    const cycles = match?.cycle ?? 0;
    replace(plot_robot, ['left', 'right'].flatMap((side) => Array.from({ length: players(side) }, (_, i) =>
      el('option', { value: `${side}-${i + 1}` }, `${names()[side]} #${i + 1} (${side}-${i + 1})`))));
    // The utility and messages plots: the match's series, one call each, in
    // the manager's default bins (the plots' 120, of the cycles the match
    // has when it answers: a running match never outgrows a width asked
    // here). The stamina plot samples the log at the same width.
    const width = plots.bin_width(cycles);
    try {
      utility_items = (await api.get(`/matches/${match_id}/utility-series`)).items;
      render_robot_plots();
    } catch (error) {
      show_error('Loading the utilities for the plot', error);
    }
    try {
      // One frame per bin of the stored game log (one page: `step`).
      stamina_frames = (await api.get(`/matches/${match_id}/frames`,
        { from: 0, to: cycles, step: width })).frames;
      render_robot_plots();
    } catch (error) {
      replace(stamina_plot_host, el('p', { class: 'empty' }, `No stamina plot: ${error.message}`));
      if (error.code !== 'log.not_found') show_error('Loading the stamina for the plot', error);
    }
    try {
      const series = plots.message_bins(
        await api.get(`/matches/${match_id}/message-series`, { direction: 'sent' }), cycles);
      const figure = plots.messages_chart(series, names());
      replace(messages_plot_host, figure, plots.save_links(figure, `match-${match_id}-messages`, plots.messages_csv(series)));
    } catch (error) {
      show_error('Loading the messages for the plot', error);
    }
    try {
      const page = await api.get(`/matches/${match_id}/tasks`, { limit: 1000 });
      const [tasks, bids, awards, kills] = await Promise.all([
        Promise.all(page.items.slice(0, kTimelineTasks).map((t) => api.get(`/matches/${match_id}/tasks/${t.id}`))),
        all_rows(api, match_id, 'bids'), all_rows(api, match_id, 'awards'),
        all_rows(api, match_id, 'events', { kind: 'robot_killed' })]);
      const rows = task_rows(tasks, bids, awards, kills, cycles);
      const figure = auction_timeline_chart(rows, (side) => names()[side] || side);
      replace(auction_plot_host, figure, plots.save_links(figure, `match-${match_id}-auctions`, timeline_csv(rows)),
        page.items.length > kTimelineTasks ? el('p', { class: 'notice' }, `The first ${kTimelineTasks} of ${page.items.length} tasks.`) : null);
    } catch (error) {
      show_error('Loading the auctions for the timeline', error);
    }
  }

  load().then(() => { if (match) load_plots(); });
  load_events();
  return () => api.abort();
}
