// The auction timeline of each task on the history page: one row per task
// from its creation to its end, with the bids heard for it, its awards, who
// held it when (the manager's applied lifecycle), how it ended, and the
// kills of its team's robots meanwhile. Each row has its own cycle scale
// (an auction lasts tens of cycles, a match thousands), written at both
// ends. The row building is pure (module tests); the figure is built once
// per call.

import { el, svg } from './dom.js';
import { csv } from './history_plots.js';
import { kOkabeIto, kTeamColor } from './palette.js';

const kHeld = new Set(['awarded', 'underway']);
const kEnded = new Set(['completed', 'failed', 'cancelled', 'expired']);

// task_phases(task, last_cycle): the task's applied lifecycle (GET
// …/tasks/{id} events) as spans [{from, to, phase, holders}] — phase
// 'bidding' (queued or bidding) or 'held' (awarded or underway, holders the
// assignees) — a new span whenever the phase or the holders change, the
// last one to the task's end (or `last_cycle` for a task still open).
export function task_phases(task, last_cycle) {
  const end = Number.isInteger(task.ended_cycle) ? task.ended_cycle : last_cycle;
  const spans = [];
  const open = (cycle, phase, holders) => {
    const last = spans[spans.length - 1];
    if (last && last.phase === phase && last.holders.join(',') === holders.join(',')) return;
    if (last) last.to = cycle;
    spans.push({ from: cycle, to: end, phase, holders });
  };
  open(task.created_cycle, 'bidding', []);
  for (const e of (task.events || []).filter((x) => x.applied !== false)) {
    if (e.cycle > end) break;
    if (kEnded.has(e.to)) break;
    open(e.cycle, kHeld.has(e.to) ? 'held' : 'bidding', kHeld.has(e.to) ? [...(e.assignees || [])].sort((a, b) => a - b) : []);
  }
  return spans.filter((s) => s.to > s.from || spans.length === 1);
}

// task_rows(tasks, bids, awards, kills, last_cycle): one row per task
// (tasks with their events), in side then id order: {side, task, kind,
// from, to, phases, bids, awards, kills, end}. Bids are /bids items (every
// team-mate reports each bid it hears: one mark per cycle and bidder, with
// its reporters); awards /awards items (one mark per cycle and assignees);
// kills /events items of kind robot_killed of the task's side within its
// span; end {cycle, status, reason} once the task ended.
export function task_rows(tasks, bids, awards, kills, last_cycle) {
  const side_of = (robot) => robot?.split('-')[0];
  const group = (rows, key_of) => {
    const out = new Map();
    for (const row of rows) {
      const key = key_of(row);
      let list = out.get(key);
      if (!list) out.set(key, (list = new Map()));
      const mark = `${row.cycle} ${row.bidder ?? (row.assignees || []).join(',')}`;
      const found = list.get(mark);
      if (found) found.reporters.push(Number(row.robot.split('-')[1]));
      else list.set(mark, { ...row, reporters: [Number(row.robot.split('-')[1])] });
    }
    return out;
  };
  const bids_of = group(bids, (b) => `${side_of(b.robot)}-${b.task}`);
  const awards_of = group(awards, (a) => `${side_of(a.robot)}-${a.task}`);
  return [...tasks].filter((t) => Number.isInteger(t.created_cycle))
    .sort((a, b) => a.side.localeCompare(b.side) || a.id - b.id)
    .map((t) => {
      const key = `${t.side}-${t.id}`;
      const to = Number.isInteger(t.ended_cycle) ? t.ended_cycle : last_cycle;
      return {
        side: t.side, task: t.id, kind: t.kind, from: t.created_cycle, to,
        phases: task_phases(t, last_cycle),
        bids: [...(bids_of.get(key)?.values() || [])].map((b) => ({ cycle: b.cycle, bidder: b.bidder, utility: b.utility,
          reporters: b.reporters })),
        awards: [...(awards_of.get(key)?.values() || [])].map((a) => ({ cycle: a.cycle, assignees: a.assignees || [],
          reassigned: Boolean(a.reassigned), reporters: a.reporters })),
        kills: kills.filter((k) => side_of(k.robot) === t.side && k.cycle >= t.created_cycle && k.cycle <= to)
          .map((k) => ({ cycle: k.cycle, robot: k.robot })),
        end: Number.isInteger(t.ended_cycle) ? { cycle: t.ended_cycle, status: t.status, reason: t.end_reason ?? null } : null,
      };
    });
}

const robots_text = (list) => list.map((u) => `#${u}`).join(' ');

// timeline_csv(rows): the timeline's data, one line per mark in cycle order
// within each task: side, task, task_kind, cycle, event (created, bid,
// award, held, bidding, killed, and the final status), robots (bidder,
// assignees, holders or the killed robot), utility (bids), detail (the
// reporters of a bid or award, the reason a task ended).
export function timeline_csv(rows) {
  const out = [];
  for (const r of rows) {
    const lines = [[r.from, 'created', '', '', '']];
    for (const p of r.phases.slice(1)) lines.push([p.from, p.phase, robots_text(p.holders), '', '']);
    for (const b of r.bids) lines.push([b.cycle, 'bid', `#${b.bidder}`, b.utility, `reported by ${robots_text(b.reporters)}`]);
    for (const a of r.awards) {
      lines.push([a.cycle, a.reassigned ? 'award (reassigned)' : 'award', robots_text(a.assignees), '', `reported by ${robots_text(a.reporters)}`]);
    }
    for (const k of r.kills) lines.push([k.cycle, 'killed', k.robot, '', '']);
    if (r.end) lines.push([r.end.cycle, r.end.status, '', '', r.end.reason ?? '']);
    lines.sort((a, b) => a[0] - b[0]);
    for (const [cycle, event, robots, utility, detail] of lines) out.push([r.side, r.task, r.kind, cycle, event, robots, utility, detail]);
  }
  return csv(['side', 'task', 'task_kind', 'cycle', 'event', 'robots', 'utility', 'detail'], out);
}

const kRowHeight = 46;
const kLabelWidth = 170;

// auction_timeline_chart(rows, team_name): one row per task on its own
// cycle scale: the bidding spans thin and grey, the held spans as bars in
// the team's colour labelled with the holders, bids as ticks above the bar,
// awards as diamonds, kills as red dashed lines, the end as a disc
// (completed) or a cross (failed, expired, cancelled); every mark's tooltip
// says what it is.
export function auction_timeline_chart(rows, team_name = (side) => side, width = 900) {
  const figure = el('figure', { class: 'chart wide' },
    el('figcaption', {}, 'Auction timeline of each task (each row on its own cycle scale)'));
  if (!rows.length) {
    figure.append(el('p', { class: 'empty' }, 'No task was injected.'));
    return figure;
  }
  const right = 60;
  const height = rows.length * kRowHeight + 8;
  const shapes = [];
  rows.forEach((r, i) => {
    const top = 4 + i * kRowHeight;
    const y = top + 24;
    const span = Math.max(1, r.to - r.from);
    const sx = (c) => kLabelWidth + ((c - r.from) / span) * (width - kLabelWidth - right);
    const color = kTeamColor[r.side] ?? kOkabeIto.blue;
    const row = svg('g', { class: 'task-row', 'data-task': `${r.side}-${r.task}` });
    row.append(svg('text', { x: kLabelWidth - 8, y: y + 4, 'text-anchor': 'end', class: 'label',
      text: `${team_name(r.side)} task ${r.task} ${r.kind ?? ''}`.trim() }));
    row.append(svg('text', { x: kLabelWidth, y: y + 20, class: 'tick', text: `c${r.from}` }));
    row.append(svg('text', { x: width - right, y: y + 20, 'text-anchor': 'end', class: 'tick', text: `c${r.to}` }));
    for (const p of r.phases) {
      const x = sx(p.from);
      const w = Math.max(1, sx(p.to) - x);
      if (p.phase === 'held') {
        row.append(svg('rect', { x, y: y - 7, width: w, height: 14, fill: color, 'fill-opacity': 0.75, class: 'held' },
          svg('title', { text: `c${p.from}–c${p.to}: held by ${robots_text(p.holders)}` })));
        if (w > 24) row.append(svg('text', { x: x + 8, y: y + 4, class: 'tick holder', text: robots_text(p.holders) }));
      } else {
        row.append(svg('rect', { x, y: y - 2, width: w, height: 4, fill: '#999', class: 'bidding' },
          svg('title', { text: `c${p.from}–c${p.to}: bidding, no holder` })));
      }
    }
    for (const b of r.bids) {
      const x = sx(b.cycle);
      row.append(svg('line', { x1: x, y1: y - 16, x2: x, y2: y - 9, stroke: kOkabeIto.black, 'stroke-width': 1.2, class: 'bid' },
        svg('title', { text: `c${b.cycle}: bid of #${b.bidder}, utility ${b.utility} (reported by ${robots_text(b.reporters)})` })));
    }
    for (const a of r.awards) {
      const x = sx(a.cycle);
      row.append(svg('path', { d: `M${x} ${y - 8}L${x + 6} ${y}L${x} ${y + 8}L${x - 6} ${y}Z`, fill: kOkabeIto.green,
        stroke: '#fff', class: 'award' },
      svg('title', { text: `c${a.cycle}: awarded to ${robots_text(a.assignees) || 'nobody'}${a.reassigned ? ' (reassigned)' : ''}` })));
    }
    for (const k of r.kills) {
      const x = sx(k.cycle);
      row.append(svg('line', { x1: x, y1: top + 4, x2: x, y2: y + 12, stroke: kOkabeIto.vermillion, 'stroke-width': 2,
        'stroke-dasharray': '3 2', class: 'kill' }, svg('title', { text: `c${k.cycle}: ${k.robot} killed` })));
    }
    if (r.end) {
      const x = sx(r.end.cycle);
      const tip = svg('title', { text: `c${r.end.cycle}: ${r.end.status}${r.end.reason ? ` (${r.end.reason})` : ''}` });
      row.append(r.end.status === 'completed'
        ? svg('circle', { cx: x, cy: y, r: 6, fill: kOkabeIto.green, stroke: '#000', class: 'end completed' }, tip)
        : svg('path', { d: `M${x - 6} ${y - 6}L${x + 6} ${y + 6}M${x + 6} ${y - 6}L${x - 6} ${y + 6}`,
          stroke: kOkabeIto.vermillion, 'stroke-width': 3, class: `end ${r.end.status}` }, tip));
    }
    shapes.push(row);
  });
  figure.append(svg('svg', { viewBox: `0 0 ${width} ${height}`, role: 'img', class: 'auction-timeline',
    'aria-label': `Auction timeline of ${rows.length} task${rows.length === 1 ? '' : 's'}; the tasks table lists the same` }, shapes));
  figure.append(el('ul', { class: 'legend' },
    el('li', {}, el('span', { class: 'swatch', style: 'border-top: 4px solid #999' }), ' bidding'),
    el('li', {}, el('span', { class: 'swatch', style: `border-top: 10px solid ${kTeamColor.left}` }), ' held (holders written)'),
    el('li', {}, '| bid'), el('li', {}, '◆ award'), el('li', {}, '● completed'), el('li', {}, '✕ failed, expired or cancelled'),
    el('li', {}, el('span', { class: 'swatch', style: `border-top: 2px dashed ${kOkabeIto.vermillion}` }), ' a robot of the team killed')));
  return figure;
}
