// The history page's plots over the match, drawn as SVG from the stored
// history: the utility and the stamina of one robot against its team's
// band, and the messages each team's layers sent (the auction timeline is
// auction_timeline.js). The manager bins the utilities and messages of the
// whole match (GET …/utility-series, …/message-series); the functions here
// shape those bins and the sampled frames for the figures, pure (module
// tests). Each plot comes with its data as CSV and can be saved as SVG;
// the figures are built once per call.

import { el, svg } from './dom.js';
import { line_chart } from './charts.js';
import { kSeries } from './palette.js';

export const kPlotBins = 120;

// bin_width(cycles, bins): cycles per bin so that the match fits in `bins`.
export function bin_width(cycles, bins = kPlotBins) {
  return Math.max(1, Math.ceil((cycles + 1) / bins));
}

// utility_band(items, robot): per bin of cycles, the best utility (over
// every target) that `robot` reported, and the lowest and highest of the
// best utilities of its team's robots that reported in the bin. Items are
// GET …/utility-series items {bin, cycle_from, cycle_to, robot, best}, one
// per robot and bin. Bins without any report of the team are left out;
// robot_best is null where the robot said nothing.
export function utility_band(items, robot) {
  const side = robot.split('-')[0];
  const bins = new Map();  // bin -> {cycle_from, cycle_to, best: Map(robot -> best utility)}
  for (const item of items) {
    if (!item.robot.startsWith(`${side}-`) || typeof item.best !== 'number') continue;
    let bin = bins.get(item.bin);
    if (!bin) bins.set(item.bin, (bin = { cycle_from: item.cycle_from, cycle_to: item.cycle_to, best: new Map() }));
    bin.best.set(item.robot, item.best);
  }
  return [...bins.keys()].sort((a, b) => a - b).map((key) => {
    const { cycle_from, cycle_to, best } = bins.get(key);
    const values = [...best.values()];
    return { cycle_from, cycle_to, robot_best: best.has(robot) ? best.get(robot) : null,
      team_min: Math.min(...values), team_max: Math.max(...values), team_robots: values.length };
  });
}

// message_bins(series, cycles): messages per bin, side and layer from a
// GET …/message-series answer {width, items: [{bin, side, layer, count}]}
// (bins without a message left out), over every bin of cycles 0..cycles
// and any later bin the answer has: [{side, layer, width, counts: [per
// bin, zeros included]}] ordered by side then layer.
export function message_bins({ width, items }, cycles) {
  const count = Math.max(Math.floor(cycles / width), ...items.map((item) => item.bin)) + 1;
  const series = new Map();
  for (const item of items) {
    const key = `${item.side} ${item.layer}`;
    let counts = series.get(key);
    if (!counts) series.set(key, (counts = new Array(count).fill(0)));
    counts[item.bin] += item.count;
  }
  return [...series.keys()].sort().map((key) => {
    const [side, layer] = key.split(' ');
    return { side, layer, width, counts: series.get(key) };
  });
}

// csv(header, rows): RFC 4180 text with CRLF line ends.
export function csv(header, rows) {
  const cell = (v) => {
    const text = v === null || v === undefined ? '' : String(v);
    return /[",\r\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
  };
  return [header, ...rows].map((r) => r.map(cell).join(',')).join('\r\n') + '\r\n';
}

export function utility_csv(band) {
  return csv(['cycle_from', 'cycle_to', 'robot_best', 'team_min', 'team_max', 'team_robots'],
    band.map((b) => [b.cycle_from, b.cycle_to, b.robot_best, b.team_min, b.team_max, b.team_robots]));
}

export function messages_csv(series) {
  const rows = [];
  for (const s of series) {
    s.counts.forEach((n, i) => rows.push([i * s.width, i * s.width + s.width - 1, s.side, s.layer, n]));
  }
  return csv(['cycle_from', 'cycle_to', 'side', 'layer', 'sent'], rows);
}

// band_points(band): the utility band as band_chart's points (each bin at
// its middle cycle).
export function band_points(band) {
  return band.map((b) => ({ x: (b.cycle_from + b.cycle_to) / 2, value: b.robot_best, low: b.team_min, high: b.team_max }));
}

// series_band(series, robot, bins): the live view's utility band, from
// CoordinatorLog series ([{label: robot, points: [[cycle, utility]…]}]):
// per bin of cycles over their span, each robot's highest point; the band
// spans the team's robots, the value is `robot`'s (null where it said
// nothing): band_chart's points, bins without any point left out.
export function series_band(series, robot, bins = 60) {
  const xs = series.flatMap((s) => s.points.map((p) => p[0]));
  if (!xs.length) return [];
  const first = Math.min(...xs);
  const width = bin_width(Math.max(...xs) - first, bins);
  const best = new Map();  // bin -> Map(robot -> highest)
  for (const s of series) {
    for (const [x, y] of s.points) {
      const bin = Math.floor((x - first) / width);
      let robots = best.get(bin);
      if (!robots) best.set(bin, (robots = new Map()));
      robots.set(s.label, Math.max(robots.get(s.label) ?? -Infinity, y));
    }
  }
  return [...best.keys()].sort((a, b) => a - b).map((bin) => {
    const values = [...best.get(bin).values()];
    return { x: first + bin * width + (width - 1) / 2, value: best.get(bin).get(robot) ?? null,
      low: Math.min(...values), high: Math.max(...values) };
  });
}

// stamina_band(frames, robot): per replay frame (GET …/frames with `step`,
// the stream's frame shape), the stamina of `robot` (null when it is not on
// the pitch) and the lowest and highest stamina of its team's robots on the
// pitch: [{x, value, low, high, robots}], frames without any left out.
export function stamina_band(frames, robot) {
  const [side, unum] = robot.split('-');
  const out = [];
  for (const f of frames) {
    const team = (f.players || []).filter((p) => p.side === side && typeof p.stamina === 'number');
    if (!team.length) continue;
    const values = team.map((p) => p.stamina);
    const own = team.find((p) => p.unum === Number(unum));
    out.push({ x: f.cycle, value: own ? own.stamina : null, low: Math.min(...values), high: Math.max(...values),
      robots: values.length });
  }
  return out;
}

// stamina_csv(frames): every robot's stamina in every sampled frame.
export function stamina_csv(frames) {
  const rows = [];
  for (const f of frames) {
    for (const p of f.players || []) {
      if (typeof p.stamina === 'number') rows.push([f.cycle, `${p.side}-${p.unum}`, p.stamina]);
    }
  }
  return csv(['cycle', 'robot', 'stamina'], rows);
}

// band_chart({title, points, robot, y_label, band_label, kind}): the team's
// band (low..high of its robots at each point) shaded, the robot's line on
// top (broken where its value is null). points [{x, value, low, high}] in
// x order; `kind` names the svg's class (utility-band, stamina-band).
export function band_chart({ title, points, robot, y_label, band_label, kind, width = 720, height = 240 }) {
  const pad = { left: 50, right: 10, top: 10, bottom: 34 };
  const figure = el('figure', { class: 'chart' }, el('figcaption', {}, title));
  if (!points.length) {
    figure.append(el('p', { class: 'empty' }, `No ${y_label} recorded.`));
    return figure;
  }
  const x_min = points[0].x;
  const x_max = Math.max(x_min + 1, points[points.length - 1].x);
  const y_top = Math.max(1, ...points.map((p) => p.high));
  const y_low = Math.min(0, ...points.map((p) => p.low));
  const sx = (x) => pad.left + ((x - x_min) / (x_max - x_min)) * (width - pad.left - pad.right);
  const sy = (y) => height - pad.bottom - ((y - y_low) / (y_top - y_low)) * (height - pad.top - pad.bottom);
  const upper = points.map((p) => `${sx(p.x).toFixed(1)} ${sy(p.high).toFixed(1)}`);
  const lower = points.map((p) => `${sx(p.x).toFixed(1)} ${sy(p.low).toFixed(1)}`).reverse();
  let line = '';
  let previous = null;
  for (const p of points) {
    if (p.value === null) { previous = null; continue; }
    line += `${previous === null ? 'M' : 'L'}${sx(p.x).toFixed(1)} ${sy(p.value).toFixed(1)}`;
    previous = p;
  }
  const label = (x, y, text, attrs = {}) => svg('text', { x, y, class: 'tick', text, ...attrs });
  figure.append(svg('svg', { viewBox: `0 0 ${width} ${height}`, role: 'img', class: kind,
    'aria-label': `${title}: the band spans the team's robots, the line is ${robot}` },
  svg('line', { x1: pad.left, y1: sy(y_low), x2: width - pad.right, y2: sy(y_low), class: 'axis' }),
  svg('line', { x1: pad.left, y1: pad.top, x2: pad.left, y2: sy(y_low), class: 'axis' }),
  label(pad.left, height - pad.bottom + 14, String(Math.round(x_min)), { 'text-anchor': 'start' }),
  label(width - pad.right, height - pad.bottom + 14, String(Math.round(x_max)), { 'text-anchor': 'end' }),
  label(pad.left - 4, sy(y_top) + 4, String(Math.round(y_top * 100) / 100), { 'text-anchor': 'end' }),
  label(pad.left - 4, sy(y_low) + 4, String(y_low), { 'text-anchor': 'end' }),
  svg('text', { x: (width + pad.left) / 2, y: height - 4, 'text-anchor': 'middle', class: 'label', text: 'cycle' }),
  svg('text', { x: 12, y: height / 2, transform: `rotate(-90 12 ${height / 2})`, 'text-anchor': 'middle',
    class: 'label', text: y_label }),
  svg('path', { d: `M${upper.join('L')}L${lower.join('L')}Z`, fill: kSeries[0], 'fill-opacity': 0.2, stroke: 'none',
    class: 'band' }, svg('title', { text: band_label })),
  svg('path', { d: line, fill: 'none', stroke: kSeries[1], 'stroke-width': 2, class: 'robot-line' },
    svg('title', { text: robot }))));
  figure.append(el('ul', { class: 'legend' },
    el('li', {}, el('span', { class: 'swatch', style: `border-top: 8px solid ${kSeries[0]}; opacity: 0.4` }), ` ${band_label}`),
    el('li', {}, el('span', { class: 'swatch', style: `border-top: 3px solid ${kSeries[1]}` }), ` ${robot}`)));
  return figure;
}

// messages_chart(series, names): one line per side and layer.
export function messages_chart(series, names) {
  return line_chart({ title: 'Messages sent per layer and team (per bin of cycles)', x_label: 'cycle', y_label: 'sent',
    width: 720,
    series: series.map((s) => ({ label: `${names[s.side] ?? s.side} ${s.layer}`,
      points: s.counts.map((n, i) => [i * s.width, n]) })) });
}

// The stylesheet's rules for chart drawings (styles.css), put into a saved
// SVG so that its axes and labels look as on the page.
const kSavedSvgStyle = '.axis{stroke:#888;stroke-width:1}.lane{stroke:#ddd;stroke-width:1}'
  + '.tick{font:11px sans-serif;fill:#333}.label{font:12px sans-serif;fill:#222}.holder{fill:#fff}';

// save_links(figure, name, csv_text): "SVG" and "CSV" links that save the
// figure's drawing and its data as match files.
export function save_links(figure, name, csv_text) {
  const save = (blob, file) => {
    const link = el('a', { href: URL.createObjectURL(blob), download: file });
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  };
  const drawing = () => {
    const node = figure.querySelector('svg');
    if (!node) return;
    const copy = node.cloneNode(true);
    copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
    // The page's stylesheet does not travel with the file: its chart rules do.
    copy.prepend(svg('style', { text: kSavedSvgStyle }));
    save(new Blob([new XMLSerializer().serializeToString(copy)], { type: 'image/svg+xml' }), `${name}.svg`);
  };
  return el('p', { class: 'plot-links' },
    el('button', { type: 'button', 'data-save': 'svg', on: { click: drawing } }, `Save ${name}.svg`), ' ',
    el('button', { type: 'button', 'data-save': 'csv',
      on: { click: () => save(new Blob([csv_text], { type: 'text/csv' }), `${name}.csv`) } }, `Save ${name}.csv`));
}
