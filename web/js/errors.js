// The visible error region (#errors): every failure the pages meet is shown
// here with its API code, never swallowed. Items stay until dismissed; the
// same message repeated (e.g. by polling) is counted, not stacked.

import { el } from './dom.js';

const shown = new Map();

// describe(error) renders an Error or ApiError as one line of text.
export function describe(error) {
  if (error && error.code) {
    const status = error.status ? ` (HTTP ${error.status})` : '';
    return `${error.code}: ${error.message}${status}`;
  }
  return error && error.message ? error.message : String(error);
}

// show_error(context, error) puts "context — description" in the region.
// A call cancelled because its page was left (code "aborted") is the
// page's own doing, not a failure, and is not shown.
export function show_error(context, error) {
  if (error && error.code === 'aborted') return;
  const region = document.getElementById('errors');
  const text = `${context} — ${describe(error)}`;
  const existing = shown.get(text);
  if (existing) {
    existing.count += 1;
    existing.counter.textContent = ` ×${existing.count}`;
    return;
  }
  const counter = el('span', { class: 'count' });
  const item = el('div', { class: 'error', role: 'alert' },
    el('span', { class: 'msg', text }), counter,
    el('button', { type: 'button', class: 'dismiss', 'aria-label': 'Dismiss error',
      on: { click: () => { shown.delete(text); item.remove(); } } }, '×'));
  shown.set(text, { count: 1, counter });
  region.append(item);
  if (error && error.details) {
    console.warn(context, error.details);
  }
}

// clear_errors() empties the region (on page change).
export function clear_errors() {
  shown.clear();
  document.getElementById('errors').replaceChildren();
}
