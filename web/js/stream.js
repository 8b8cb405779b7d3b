// The WebSocket stream of one match (/api/v1/stream?match=ID). Parses each
// text frame and hands it to the handler for its "type". Reconnects after a
// lost connection while the match may still be live (up to kMaxRetries in a
// row, with a growing delay); every failure is reported, never swallowed.
// Owned by the live page; close() ends it for good.

import { stream_url } from './api.js';

const kMaxRetries = 5;

export class MatchStream {
  // handlers: {frame, telemetry, process, status, task, gap} each
  // (message) → void; on_state(text) is told "connecting", "open", "closed";
  // on_error(error). telemetry_kinds: the telemetry events the page uses;
  // the manager sends no others (a busy match streams thousands of
  // say/blocked/play events per second that the page would only throw
  // away). A `gap` message says the manager dropped that many events for
  // this slow reader: the handler reads the stored history again.
  constructor(match, handlers, on_state, on_error, telemetry_kinds = null) {
    this.kinds_ = telemetry_kinds;
    this.match_ = match;
    this.handlers_ = handlers;
    this.on_state_ = on_state;
    this.on_error_ = on_error;
    this.socket_ = null;
    this.closed_ = false;
    this.retries_ = 0;
    this.timer_ = 0;
    this.live_ = true;
    this.counts_ = { messages: 0, bytes: 0, gaps: 0, dropped: 0, handle_ms: 0 };
  }

  // counts() → {messages, bytes, gaps, dropped, handle_ms}: what arrived so
  // far, the gap notices among it and the events they say were dropped, and
  // the time spent.
  counts() {
    return { ...this.counts_ };
  }

  // finished() tells the stream that the match ended, so a close that
  // follows is expected and not retried.
  finished() {
    this.live_ = false;
  }

  open() {
    this.on_state_('connecting');
    const socket = new WebSocket(stream_url(this.match_, this.kinds_));
    this.socket_ = socket;
    socket.onopen = () => {
      this.retries_ = 0;
      this.on_state_('open');
    };
    socket.onmessage = (event) => this.dispatch_(event.data);
    socket.onclose = (event) => {
      if (this.socket_ !== socket) return;
      this.socket_ = null;
      this.on_state_('closed');
      if (this.closed_ || !this.live_) return;
      if (this.retries_ >= kMaxRetries) {
        this.on_error_(new Error(`stream closed (code ${event.code}); gave up after ${kMaxRetries} retries`));
        return;
      }
      this.retries_ += 1;
      this.on_error_(new Error(`stream closed (code ${event.code}${event.reason ? `, ${event.reason}` : ''}); reconnecting`));
      this.timer_ = setTimeout(() => this.open(), 500 * 2 ** this.retries_);
    };
  }

  close() {
    this.closed_ = true;
    clearTimeout(this.timer_);
    if (this.socket_) {
      const socket = this.socket_;
      this.socket_ = null;
      socket.close(1000, 'page closed');
    }
  }

  dispatch_(data) {
    const start = performance.now();
    this.counts_.messages += 1;
    this.counts_.bytes += data.length;
    this.handle_(data);
    this.counts_.handle_ms += performance.now() - start;
  }

  handle_(data) {
    let message;
    try {
      message = JSON.parse(data);
    } catch (error) {
      this.on_error_(new Error(`stream sent a frame that is not JSON: ${error.message}`));
      return;
    }
    if (message.type === 'gap') {
      this.counts_.gaps += 1;
      this.counts_.dropped += message.dropped;
    }
    const handler = this.handlers_[message.type];
    if (handler) handler(message);
  }
}
