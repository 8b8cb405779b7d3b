// Client of the manager's REST API (/api/v1). Every call returns the parsed
// JSON body (or text for text/* answers) and rejects with an ApiError that
// carries the API's stable error code, message and field details. A 401 asks
// the person for the token once and repeats the call with it.

import { ask_token, token } from './token.js';

export const kApiBase = '/api/v1';

export class ApiError extends Error {
  constructor(status, code, message, details = []) {
    super(message);
    this.name = 'ApiError';
    this.status = status;
    this.code = code;
    this.details = details;
  }
}

// url(path, query) builds an absolute API path; query values that are '',
// null or undefined are left out.
export function url(path, query = {}) {
  const params = new URLSearchParams();
  for (const [key, value] of Object.entries(query)) {
    if (value !== '' && value !== null && value !== undefined) params.set(key, String(value));
  }
  const qs = params.toString();
  return `${kApiBase}${path}${qs ? `?${qs}` : ''}`;
}

async function error_of(response) {
  let body = null;
  try {
    body = await response.json();
  } catch {
    body = null;
  }
  const error = body && body.error;
  if (error && error.code) {
    return new ApiError(response.status, error.code, error.message || '', error.details || []);
  }
  return new ApiError(response.status, 'http.error', `${response.status} ${response.statusText}`);
}

async function send(method, target, body, accept, signal) {
  const headers = { Accept: accept };
  const bearer = token();
  if (bearer) headers.Authorization = `Bearer ${bearer}`;
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  let response;
  try {
    response = await fetch(target, {
      method, headers, body: body === undefined ? undefined : JSON.stringify(body), signal,
    });
  } catch (cause) {
    if (cause.name === 'AbortError') throw aborted();
    throw new ApiError(0, 'network', `the manager did not answer (${cause.message})`);
  }
  return response;
}

const aborted = () => new ApiError(0, 'aborted', 'the page that asked was closed');

// read(response) is its body as JSON (application/json), a string (text/*)
// or null (no body); a body cut off by the page's abort rejects as "aborted".
async function read(response) {
  const type = response.headers.get('Content-Type') || '';
  try {
    if (response.status === 204) return null;
    if (type.includes('json')) return await response.json();
    return await response.text();
  } catch (cause) {
    if (cause.name === 'AbortError') throw aborted();
    throw cause;
  }
}

// request(method, path, {query, body, accept, signal}) performs one call.
// Resolves to JSON (application/json), a string (text/*), or null (no body).
// An aborted signal rejects with code "aborted".
export async function request(method, path, { query = {}, body, accept = 'application/json', signal } = {}) {
  const target = url(path, query);
  let response = await send(method, target, body, accept, signal);
  if (response.status === 401) {
    const refused = await error_of(response);
    const given = await ask_token(refused.code);
    if (given === null) throw refused;
    response = await send(method, target, body, accept, signal);
  }
  if (!response.ok) throw await error_of(response);
  return read(response);
}

export const get = (path, query) => request('GET', path, { query });
export const post = (path, body = {}) => request('POST', path, { body });

// scoped() → a client for one page: {get, post, del, get_text, abort}.
// abort() cancels every call still in flight (on leaving the page), so a
// closed page's slow calls do not hold the browser's few connections to
// the manager while the next page waits.
export function scoped() {
  const controller = new AbortController();
  const signal = controller.signal;
  return {
    get: (path, query) => request('GET', path, { query, signal }),
    post: (path, body = {}) => request('POST', path, { body, signal }),
    del: (path) => request('DELETE', path, { signal }),
    get_text: (path, query, accept = 'text/plain') => request('GET', path, { query, accept, signal }),
    abort: () => controller.abort(),
  };
}

// stream_url(match, telemetry_kinds) is the WebSocket address of a match's
// stream, with the token as query parameter (browsers cannot set headers on
// WebSockets) and, given a set of telemetry kinds, only those asked for.
export function stream_url(match, telemetry_kinds = null) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  const query = { match };
  if (telemetry_kinds) query.telemetry = [...telemetry_kinds].join(',');
  const bearer = token();
  if (bearer) query.token = bearer;
  return `${scheme}//${location.host}${url('/stream', query)}`;
}
