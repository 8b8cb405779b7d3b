// Two small SVG charts written for the coordinator panels: a line chart
// (utilities over cycles) and a grouped horizontal bar chart (messages per
// layer). Pure functions of their data: each call returns a new <figure>.

import { el, svg } from './dom.js';
import { kDashes, kSeries, kTraffic } from './palette.js';

function ticks(min, max, count) {
  if (max <= min) return [min];
  const raw = (max - min) / count;
  const magnitude = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * magnitude).find((s) => s >= raw);
  const out = [];
  for (let v = Math.ceil(min / step) * step; v <= max + 1e-9; v += step) out.push(Number(v.toFixed(6)));
  return out;
}

// line_chart({title, series: [{label, points: [[x, y]...]}], x_label,
// y_label, y_max, gap}) draws one line per series, broken where two points
// are more than `gap` apart in x (a robot that was silent or dead); colors
// and dashes follow the series order (palette kSeries, then dash patterns).
export function line_chart({ title, series, x_label, y_label, y_max = null, gap = Infinity, width = 560, height = 220 }) {
  const pad = { left: 44, right: 10, top: 10, bottom: 34 };
  const all = series.flatMap((s) => s.points);
  const figure = el('figure', { class: 'chart' }, el('figcaption', {}, title));
  if (all.length === 0) {
    figure.append(el('p', { class: 'empty' }, 'No data yet.'));
    return figure;
  }
  const x_min = Math.min(...all.map((p) => p[0]));
  const x_max = Math.max(x_min + 1, ...all.map((p) => p[0]));
  const y_top = y_max ?? Math.max(1, ...all.map((p) => p[1]));
  const sx = (x) => pad.left + ((x - x_min) / (x_max - x_min)) * (width - pad.left - pad.right);
  const sy = (y) => height - pad.bottom - (y / y_top) * (height - pad.top - pad.bottom);
  const axis = [
    svg('line', { x1: pad.left, y1: sy(0), x2: width - pad.right, y2: sy(0), class: 'axis' }),
    svg('line', { x1: pad.left, y1: pad.top, x2: pad.left, y2: sy(0), class: 'axis' }),
    ...ticks(x_min, x_max, 6).map((t) => svg('text', { x: sx(t), y: height - pad.bottom + 14,
      'text-anchor': 'middle', class: 'tick', text: String(t) })),
    ...ticks(0, y_top, 4).map((t) => svg('text', { x: pad.left - 4, y: sy(t) + 4,
      'text-anchor': 'end', class: 'tick', text: String(t) })),
    svg('text', { x: (width + pad.left) / 2, y: height - 4, 'text-anchor': 'middle', class: 'label', text: x_label }),
    svg('text', { x: 12, y: height / 2, transform: `rotate(-90 12 ${height / 2})`, 'text-anchor': 'middle',
      class: 'label', text: y_label }),
  ];
  const path_of = (points) => points.map((p, j) => {
    const move = j === 0 || p[0] - points[j - 1][0] > gap;
    return `${move ? 'M' : 'L'}${sx(p[0]).toFixed(1)} ${sy(p[1]).toFixed(1)}`;
  }).join('');
  const lines = series.map((s, i) => svg('path', {
    d: path_of(s.points),
    fill: 'none', stroke: kSeries[i % kSeries.length], 'stroke-width': 2,
    'stroke-dasharray': kDashes[Math.floor(i / kSeries.length) % kDashes.length] || null,
  }, svg('title', { text: s.label })));
  figure.append(svg('svg', { viewBox: `0 0 ${width} ${height}`, role: 'img',
    'aria-label': `${title}: ${series.length} series` }, axis, lines));
  figure.append(el('ul', { class: 'legend' }, series.map((s, i) => el('li', {},
    el('span', { class: 'swatch', style: `border-top: 3px ${i >= kSeries.length ? 'dashed' : 'solid'} ${kSeries[i % kSeries.length]}` }),
    ` ${s.label}`))));
  return figure;
}

// bar_chart({title, groups: [{label, bars: [{label, value, color}]}], unit})
// draws grouped horizontal bars with their values written beside them.
export function bar_chart({ title, groups, unit = '', width = 560 }) {
  const bar_h = 14;
  const gap = 10;
  const label_w = 150;
  const figure = el('figure', { class: 'chart' }, el('figcaption', {}, title));
  if (groups.length === 0) {
    figure.append(el('p', { class: 'empty' }, 'No data yet.'));
    return figure;
  }
  const max = Math.max(1, ...groups.flatMap((g) => g.bars.map((b) => b.value)));
  const value_w = 90;
  const scale = (width - label_w - value_w) / max;
  let y = 4;
  const shapes = [];
  for (const group of groups) {
    const top = y;
    for (const bar of group.bars) {
      shapes.push(svg('rect', { x: label_w, y, width: Math.max(1, bar.value * scale), height: bar_h, fill: bar.color },
        svg('title', { text: `${group.label} ${bar.label}: ${bar.value}${unit}` })));
      shapes.push(svg('text', { x: label_w + bar.value * scale + 4, y: y + bar_h - 3, class: 'tick',
        text: `${bar.label} ${bar.value}${unit}` }));
      y += bar_h + 2;
    }
    shapes.push(svg('text', { x: label_w - 6, y: (top + y) / 2 + 4, 'text-anchor': 'end', class: 'label',
      text: group.label }));
    y += gap;
  }
  figure.append(svg('svg', { viewBox: `0 0 ${width} ${y}`, role: 'img', 'aria-label': title }, shapes));
  return figure;
}

// traffic_chart(messages, names, title) draws a summary's `messages` object
// ({left: {layer: {sent, heard, blocked}}, right: …}) as one group of three
// bars per side and layer; names maps side → team name for the labels.
export function traffic_chart(messages, names = {}, title = 'Messages per layer (count)') {
  const groups = [];
  for (const side of ['left', 'right']) {
    for (const [layer, counts] of Object.entries(messages?.[side] || {})) {
      groups.push({ label: `${names[side] || side} · ${layer}`,
        bars: ['sent', 'heard', 'blocked'].map((k) => ({ label: k, value: counts[k] || 0, color: kTraffic[k] })) });
    }
  }
  return bar_chart({ title, groups });
}

// histogram_chart({title, bins: [{x, count}], mean, x_label, y_max}) draws
// one bar per bin (goal differentials of an experiment arm: figures 5.1-5.8
// of the thesis), the count above each non-empty bar and the sample mean as
// a dashed line; y_max lets several arms share one count scale.
export function histogram_chart({ title, bins, mean = null, x_label = '', y_max = null, width = 420, height = 200 }) {
  const pad = { left: 34, right: 8, top: 14, bottom: 34 };
  const figure = el('figure', { class: 'chart' }, el('figcaption', {}, title));
  const top = Math.max(1, y_max ?? 0, ...bins.map((b) => b.count));
  const slot = (width - pad.left - pad.right) / Math.max(1, bins.length);
  const sy = (n) => height - pad.bottom - (n / top) * (height - pad.top - pad.bottom);
  const sx = (x) => pad.left + (x - bins[0].x + 0.5) * slot;
  const shapes = [
    svg('line', { x1: pad.left, y1: sy(0), x2: width - pad.right, y2: sy(0), class: 'axis' }),
    svg('line', { x1: pad.left, y1: pad.top, x2: pad.left, y2: sy(0), class: 'axis' }),
    ...ticks(0, top, 4).map((t) => svg('text', { x: pad.left - 4, y: sy(t) + 4, 'text-anchor': 'end', class: 'tick', text: String(t) })),
    svg('text', { x: (width + pad.left) / 2, y: height - 4, 'text-anchor': 'middle', class: 'label', text: x_label }),
  ];
  const label_every = Math.ceil(bins.length / 16);
  bins.forEach((b, i) => {
    const x = pad.left + i * slot;
    if (b.count > 0) {
      shapes.push(svg('rect', { x: x + 1, y: sy(b.count), width: Math.max(1, slot - 2), height: sy(0) - sy(b.count),
        fill: kSeries[0], class: 'bar', 'data-x': b.x, 'data-count': b.count },
      svg('title', { text: `${b.x}: ${b.count}` })));
      shapes.push(svg('text', { x: x + slot / 2, y: sy(b.count) - 2, 'text-anchor': 'middle', class: 'tick', text: String(b.count) }));
    }
    if (i % label_every === 0) {
      shapes.push(svg('text', { x: x + slot / 2, y: height - pad.bottom + 14, 'text-anchor': 'middle', class: 'tick', text: String(b.x) }));
    }
  });
  if (mean !== null && bins.length > 0) {
    shapes.push(svg('line', { x1: sx(mean), y1: pad.top, x2: sx(mean), y2: sy(0), stroke: kSeries[3], 'stroke-width': 2,
      'stroke-dasharray': '5 3', class: 'mean' }, svg('title', { text: `mean ${mean.toFixed(2)}` })));
  }
  const total = bins.reduce((sum, b) => sum + b.count, 0);
  figure.append(svg('svg', { viewBox: `0 0 ${width} ${height}`, role: 'img', class: 'histogram',
    'aria-label': `${title}: ${total} games` }, shapes));
  return figure;
}
