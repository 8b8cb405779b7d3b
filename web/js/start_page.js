// Start-a-match page: a form for the create body of POST /matches. The form
// does not validate on its own (novalidate): the API is the one judge, and
// each entry of its `details` is shown next to the field it names.

import { scoped } from './api.js';
import { kArchitectures, kDefaultTalking } from './architectures.js';
import { el, replace } from './dom.js';
import { describe, show_error } from './errors.js';

const kFormations = ['', '4-4-2', '4-3-3', '4-2-4', '3-3-4', '2-4-4'];
const kLayers = ['controller', 'sequencer', 'deliberator', 'coordinator'];

// field(path, label, control, hint) wraps a control with its label, a hint
// and the error slot that API details for `path` go to.
function field(path, label, control, hint = '') {
  const id = `fld-${path.replaceAll('.', '-').replaceAll(':', '_')}`;
  control.id = id;
  control.dataset.field = path;
  const error = el('span', { class: 'field-error', id: `${id}-err`, 'data-error-for': path });
  control.setAttribute('aria-describedby', `${id}-err${hint ? ` ${id}-hint` : ''}`);
  return el('div', { class: 'field' },
    el('label', { for: id }, label), control,
    hint ? el('span', { class: 'hint', id: `${id}-hint` }, hint) : null, error);
}

// team_fieldset(side, defaults) is one side of the form: hamr-agent robots
// (architecture, formation, talking layers), or a named team of the
// manager's teams file (GET /teams; issue 12), which brings its own stack:
// then only its name and robot count may be changed. add_named(teams) adds
// the named teams to the Team drop-down, in place.
function team_fieldset(side, defaults) {
  const source = el('select', { name: `${side}.team` },
    el('option', { value: '' }, 'hamr-agent robots'));
  const source_hint = el('span', { class: 'hint', id: `fld-${side}-team-hint` }, '');
  const named = new Map();
  const name = el('input', { name: `${side}.name`, value: defaults.name, maxlength: 15, autocomplete: 'off' });
  const architecture = el('select', { name: `${side}.architecture` },
    kArchitectures.map((a) => el('option', { value: a }, a)));
  architecture.value = defaults.architecture;
  const players = el('input', { name: `${side}.players`, type: 'number', min: 1, max: 11, value: 11 });
  const formation = el('select', { name: `${side}.options.formation` },
    kFormations.map((f) => el('option', { value: f }, f || '(agent default)')));
  const layers = kLayers.map((layer) => el('label', { class: 'check' },
    el('input', { type: 'checkbox', name: `${side}.options.comm_layers`, value: layer,
      checked: (kDefaultTalking[defaults.architecture] ?? []).includes(layer) }), ` ${layer}`));
  architecture.addEventListener('change', () => {
    for (const box of layers.map((l) => l.querySelector('input'))) {
      box.checked = (kDefaultTalking[architecture.value] ?? []).includes(box.value);
    }
  });
  const layer_group = el('fieldset', { class: 'inline', 'data-field': `${side}.options.comm_layers` },
    el('legend', {}, 'Layers allowed to talk'), layers,
    el('span', { class: 'field-error', 'data-error-for': `${side}.options.comm_layers` }));
  const source_field = field(`${side}.team`, 'Team', source);
  source_field.insertBefore(source_hint, source_field.querySelector('.field-error'));
  const agent_fields = [field(`${side}.architecture`, 'Architecture', architecture),
    field(`${side}.options.formation`, 'Formation', formation), layer_group];
  source.addEventListener('change', () => {
    const entry = named.get(source.value);
    for (const node of agent_fields) node.hidden = Boolean(entry);
    if (entry) {
      name.value = entry.team.name ?? entry.name;
      players.value = entry.team.players ?? 11;
      source_hint.textContent = entry.binary
        ? `${entry.binary}${entry.binary_exists ? '' : ' — not found on the manager'}` : '';
    } else {
      name.value = defaults.name;
      players.value = 11;
      source_hint.textContent = '';
    }
  });
  return {
    node: el('fieldset', { class: 'team' }, el('legend', {}, side === 'left' ? 'Left team' : 'Right team'),
      source_field,
      field(`${side}.name`, 'Name', name, '1–15 characters: letters, digits, _ or -'),
      agent_fields[0],
      field(`${side}.players`, 'Robots', players, '1–11'),
      agent_fields[1], agent_fields[2]),
    add_named(teams) {
      for (const entry of teams) {
        if (named.has(entry.name)) continue;
        named.set(entry.name, entry);
        const kind = entry.team.kind === 'command' ? 'command' : entry.team.architecture ?? 'hamr';
        source.append(el('option', { value: entry.name }, `${entry.name} (${kind})`));
      }
    },
    value() {
      if (named.has(source.value)) {
        return { team: source.value, name: name.value.trim(), players: Number(players.value) };
      }
      const team = { name: name.value.trim(), architecture: architecture.value,
        players: Number(players.value), options: {} };
      if (formation.value) team.options.formation = formation.value;
      team.options.comm_layers = layers.map((l) => l.querySelector('input'))
        .filter((box) => box.checked).map((box) => box.value);
      return team;
    },
  };
}

// typed(text): "true"/"false" as booleans, decimal numbers as numbers, any
// other text as the string itself (the API takes all three).
function typed(text) {
  if (text === 'true' || text === 'false') return text === 'true';
  return /^-?\d+(\.\d+)?$/.test(text) ? Number(text) : text;
}

// options_of(text) parses "server::name=value" lines into an object; blank
// lines are skipped; a line without '=' is returned as an error string.
function options_of(text) {
  const options = {};
  for (const [index, raw] of text.split('\n').entries()) {
    const line = raw.trim();
    if (!line) continue;
    const eq = line.indexOf('=');
    if (eq <= 0) return { error: `line ${index + 1}: expected server::name=value` };
    options[line.slice(0, eq).trim()] = typed(line.slice(eq + 1).trim());
  }
  return { options };
}

export function mount(main) {
  const api = scoped();
  const kind = el('select', { name: 'server.kind' },
    el('option', { value: 'embedded' }, 'embedded (hamr-sim)'),
    el('option', { value: 'rcssserver' }, 'rcssserver'),
    el('option', { value: 'external' }, 'external (already running)'));
  const binary = el('input', { name: 'server.binary', placeholder: '/usr/bin/rcssserver' });
  const host = el('input', { name: 'server.host', value: '127.0.0.1' });
  const port = el('input', { name: 'server.port', type: 'number', min: 1, max: 65535, value: 6000 });
  const clock = el('select', { name: 'server.synch_mode' },
    el('option', { value: 'true' }, 'synchronous (as fast as the robots think)'),
    el('option', { value: 'false' }, 'real time (10 cycles/s)'));
  const half_time = el('input', { name: 'server.half_time', type: 'number', min: 1, value: 300 });
  const seed = el('input', { name: 'server.seed', type: 'number', min: 0, placeholder: 'random' });
  const options = el('textarea', { name: 'server.options', rows: 3,
    placeholder: 'server::drop_ball_time=100' });
  const binary_field = field('server.binary', 'rcssserver binary', binary);
  const host_field = field('server.host', 'Host', host);
  const port_field = field('server.port', 'Player port', port);

  const seed_field = field('server.seed', 'Seed', seed, 'leave empty to let the manager choose (it is recorded); only hamr-sim takes one');

  function show_kind_fields() {
    seed_field.hidden = kind.value !== 'embedded';
    binary_field.hidden = kind.value !== 'rcssserver';
    host_field.hidden = kind.value !== 'external';
    port_field.hidden = kind.value !== 'external';
  }
  kind.addEventListener('change', show_kind_fields);

  const left = team_fieldset('left', { name: 'HAMR', architecture: 'hamr' });
  const right = team_fieldset('right', { name: 'Reactive', architecture: 'reactive' });
  // The named teams (either side may play one); a manager without a teams
  // file lists none, and the form works as before.
  api.get('/teams').then((teams) => {
    for (const team of [left, right]) team.add_named(teams.items ?? []);
  }).catch(() => {});
  const form_errors = el('ul', { class: 'form-errors', 'aria-live': 'polite' });
  const submit = el('button', { type: 'submit', class: 'primary' }, 'Start match');

  function clear_field_errors(form) {
    for (const slot of form.querySelectorAll('[data-error-for]')) slot.textContent = '';
    for (const control of form.querySelectorAll('[aria-invalid]')) control.removeAttribute('aria-invalid');
    form_errors.replaceChildren();
  }

  // show_details(form, details) puts each API detail next to its field;
  // details naming no field on the form are listed above the button.
  function show_details(form, details) {
    let first = null;
    for (const detail of details) {
      const path = detail.field || '';
      let slot = null;
      for (let p = path; p && !slot; p = p.includes('.') ? p.slice(0, p.lastIndexOf('.')) : '') {
        slot = form.querySelector(`[data-error-for="${CSS.escape(p)}"]`);
      }
      if (slot) {
        slot.textContent = slot.textContent ? `${slot.textContent}; ${detail.message}` : detail.message;
        const control = form.querySelector(`[data-field="${CSS.escape(slot.dataset.errorFor)}"]`);
        control?.setAttribute('aria-invalid', 'true');
        first = first || control;
      } else {
        form_errors.append(el('li', {}, `${path || 'request'}: ${detail.message}`));
      }
    }
    (first || form_errors).focus?.();
  }

  function body() {
    const server = { kind: kind.value, synch_mode: clock.value === 'true',
      half_time: Number(half_time.value) };
    if (kind.value === 'rcssserver') server.binary = binary.value.trim();
    if (kind.value === 'external') {
      server.host = host.value.trim();
      server.port = Number(port.value);
    }
    if (kind.value === 'embedded' && seed.value !== '') server.seed = Number(seed.value);
    const parsed = options_of(options.value);
    if (parsed.error) return { error: parsed.error };
    if (Object.keys(parsed.options).length) server.options = parsed.options;
    return { value: { server, left: left.value(), right: right.value() } };
  }

  const form = el('form', { class: 'start', novalidate: true, 'aria-labelledby': 'start-title',
    on: { submit: async (event) => {
      event.preventDefault();
      clear_field_errors(form);
      const made = body();
      if (made.error) {
        show_details(form, [{ field: 'server.options', message: made.error }]);
        return;
      }
      submit.disabled = true;
      try {
        const match = await api.post('/matches', made.value);
        location.hash = `#/matches/${match.id}`;
      } catch (error) {
        if (error.details && error.details.length) {
          form_errors.append(el('li', {}, describe(error)));
          show_details(form, error.details);
        } else {
          show_error('Starting a match', error);
        }
      } finally {
        submit.disabled = false;
      }
    } } },
  el('fieldset', { class: 'server' }, el('legend', {}, 'Server'),
    field('server.kind', 'Kind', kind), binary_field, host_field, port_field,
    field('server.synch_mode', 'Clock', clock),
    field('server.half_time', 'Half time (s)', half_time, 'simulated seconds; 10 cycles per second'),
    seed_field,
    field('server.options', 'Server options', options, 'one server::name=value per line')),
  left.node, right.node, form_errors, el('div', { class: 'actions' }, submit));
  form_errors.tabIndex = -1;
  show_kind_fields();
  replace(main, el('h2', { id: 'start-title' }, 'Start a match'), form);
  return () => api.abort();
}
