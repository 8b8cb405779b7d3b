// Matches page: the list of running and past matches with filters and
// paging, refreshed every two seconds so status and score stay live.

import { scoped } from './api.js';
import { kArchitectures } from './architectures.js';
import { el, replace } from './dom.js';
import { experiment_link } from './experiment_link.js';
import { show_error } from './errors.js';
import * as fmt from './format.js';
import { kStatusClass } from './palette.js';

const kPageSize = 20;
const kPollMs = 2000;
const kStatuses = ['starting', 'running', 'finished', 'stopped', 'failed', 'aborted'];

const state = { status: '', team: '', architecture: '', offset: 0 };

function team_cell(team) {
  return el('td', {}, el('span', { class: 'team' }, team?.name ?? '—'),
    el('span', { class: 'arch' }, ` (${team?.architecture ?? '?'})`));
}

function row(match, on_stop) {
  const live = match.status === 'running' || match.status === 'starting';
  return el('tr', { dataset: { match: match.id, status: match.status } },
    el('th', { scope: 'row' }, `#${match.id}`),
    el('td', {}, el('span', { class: `status ${kStatusClass[match.status] || ''}` }, match.status),
      match.error ? el('span', { class: 'why', text: ` ${match.error}` }) : null),
    team_cell(match.left),
    el('td', { class: 'num score' }, fmt.score(match)),
    team_cell(match.right),
    el('td', { class: 'num' }, fmt.cycles(match.cycle)),
    el('td', {}, fmt.when(match.created_at)),
    el('td', { class: 'actions' },
      el('a', { href: `#/matches/${match.id}`, 'data-key': `live-${match.id}` }, 'Live'), ' ',
      el('a', { href: `#/matches/${match.id}/history`, 'data-key': `history-${match.id}` }, 'History'), ' ',
      match.experiment ? [experiment_link(match), ' '] : null,
      live ? el('button', { type: 'button', 'data-key': `stop-${match.id}`,
        on: { click: () => on_stop(match) } }, 'Stop') : null));
}

// mount(main) shows the page; returns its teardown.
export function mount(main) {
  const api = scoped();
  let timer = null;
  let last = '';
  let busy = false;
  const table_host = el('div', { class: 'table-host' });
  const pager = el('div', { class: 'pager' });

  const status = el('select', { id: 'f-status', name: 'status' },
    el('option', { value: '' }, 'any'), kStatuses.map((s) => el('option', { value: s }, s)));
  const team = el('input', { id: 'f-team', name: 'team', maxlength: 15, placeholder: 'e.g. HAMR' });
  const architecture = el('select', { id: 'f-arch', name: 'architecture' },
    el('option', { value: '' }, 'any'), kArchitectures.map((a) => el('option', { value: a }, a)));
  status.value = state.status;
  team.value = state.team;
  architecture.value = state.architecture;

  const filters = el('form', { class: 'filters', role: 'search', 'aria-label': 'Filter matches',
    on: { submit: (event) => {
      event.preventDefault();
      Object.assign(state, { status: status.value, team: team.value.trim(),
        architecture: architecture.value, offset: 0 });
      refresh(true);
    } } },
  el('label', { for: 'f-status' }, 'Status'), status,
  el('label', { for: 'f-team' }, 'Team'), team,
  el('label', { for: 'f-arch' }, 'Architecture'), architecture,
  el('button', { type: 'submit' }, 'Apply'));

  async function stop(match) {
    try {
      await api.post(`/matches/${match.id}/stop`);
    } catch (error) {
      show_error(`Stopping match #${match.id}`, error);
    }
    refresh(true);
  }

  function render(page) {
    const focused = document.activeElement?.dataset?.key;
    if (page.items.length === 0) {
      replace(table_host, el('p', { class: 'empty' }, 'No match matches these filters. ',
        el('a', { href: '#/matches/new' }, 'Start one.')));
    } else {
      replace(table_host, el('table', { class: 'matches' },
        el('caption', {}, `${page.total} matches`),
        el('thead', {}, el('tr', {}, ['Match', 'Status', 'Left', 'Score', 'Right', 'Cycle', 'Created', 'Open']
          .map((h) => el('th', { scope: 'col' }, h)))),
        el('tbody', {}, page.items.map((m) => row(m, stop)))));
    }
    const first = page.total === 0 ? 0 : page.offset + 1;
    const end = Math.min(page.offset + page.items.length, page.total);
    replace(pager,
      el('button', { type: 'button', 'data-key': 'prev', disabled: page.offset === 0,
        on: { click: () => { state.offset = Math.max(0, state.offset - kPageSize); refresh(true); } } }, '← Previous'),
      el('span', { 'aria-live': 'polite' }, ` ${first}–${end} of ${page.total} `),
      el('button', { type: 'button', 'data-key': 'next', disabled: end >= page.total,
        on: { click: () => { state.offset += kPageSize; refresh(true); } } }, 'Next →'));
    if (focused) main.querySelector(`[data-key="${focused}"]`)?.focus();
  }

  async function refresh(force = false) {
    if (busy && !force) return;
    busy = true;
    try {
      const page = await api.get('/matches', {
        status: state.status, team: state.team, architecture: state.architecture,
        limit: kPageSize, offset: state.offset,
      });
      const text = JSON.stringify(page);
      if (force || text !== last) {
        last = text;
        render(page);
      }
    } catch (error) {
      show_error('Listing matches', error);
    } finally {
      busy = false;
    }
  }

  replace(main, el('h2', {}, 'Matches'), filters, table_host, pager);
  refresh(true);
  timer = setInterval(() => { if (!document.hidden) refresh(); }, kPollMs);
  return () => {
    clearInterval(timer);
    api.abort();
  };
}
