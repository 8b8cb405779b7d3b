// Draws only the newest stream frame, once per animation frame. Frames that
// arrive faster than the display refreshes replace each other (counted as
// superseded), so a fast synchronous match never builds a backlog. While it
// runs it also measures the animation frames the page missed: a gap between
// two requestAnimationFrame callbacks longer than 1.5 refresh intervals
// counts gap/interval − 1 dropped frames. Single-threaded (the page's event
// loop); owned by the live page.

export class RenderLoop {
  // draw(frame) paints one frame; expected_robots is the number of robots a
  // "full" frame holds (for the time-to-first-full-render measure).
  constructor(draw, expected_robots) {
    this.draw_ = draw;
    this.expected_ = expected_robots;
    this.newest_ = null;
    this.drawn_ = null;
    this.handle_ = 0;
    this.last_tick_ = 0;
    this.interval_ = 1000 / 60;
    this.stats_ = {
      frames_received: 0, frames_drawn: 0, frames_superseded: 0,
      animation_frames: 0, animation_frames_dropped: 0, longest_gap_ms: 0,
      draw_ms_total: 0, draw_ms_max: 0, first_frame_ms: null, first_full_render_ms: null,
    };
    this.pending_since_draw_ = 0;
    this.tick_ = this.tick_.bind(this);
  }

  set_expected(count) {
    this.expected_ = count;
  }

  // offer(frame) makes frame the newest; the next animation frame draws it.
  offer(frame) {
    this.stats_.frames_received += 1;
    this.pending_since_draw_ += 1;
    this.newest_ = frame;
  }

  // redraw() draws the newest frame again at the next animation frame (after
  // a selection change, say).
  redraw() {
    this.drawn_ = null;
  }

  start() {
    if (!this.handle_) this.handle_ = requestAnimationFrame(this.tick_);
  }

  stop() {
    cancelAnimationFrame(this.handle_);
    this.handle_ = 0;
  }

  // stats() is a copy of the counters, with the mean draw time.
  stats() {
    const s = { ...this.stats_ };
    s.draw_ms_mean = s.frames_drawn ? s.draw_ms_total / s.frames_drawn : 0;
    s.refresh_interval_ms = this.interval_;
    return s;
  }

  tick_(now) {
    this.handle_ = requestAnimationFrame(this.tick_);
    const s = this.stats_;
    if (this.last_tick_ && !document.hidden) {
      const gap = now - this.last_tick_;
      s.animation_frames += 1;
      if (gap > 0 && gap < this.interval_ * 0.9) this.interval_ = Math.max(gap, 1000 / 240);
      if (gap > this.interval_ * 1.5) s.animation_frames_dropped += Math.round(gap / this.interval_) - 1;
      if (gap > s.longest_gap_ms) s.longest_gap_ms = gap;
    }
    this.last_tick_ = document.hidden ? 0 : now;
    const frame = this.newest_;
    if (!frame || frame === this.drawn_) return;
    if (this.pending_since_draw_ > 1) s.frames_superseded += this.pending_since_draw_ - 1;
    this.pending_since_draw_ = 0;
    const start = performance.now();
    this.draw_(frame);
    const took = performance.now() - start;
    this.drawn_ = frame;
    s.frames_drawn += 1;
    s.draw_ms_total += took;
    if (took > s.draw_ms_max) s.draw_ms_max = took;
    if (s.first_frame_ms === null) s.first_frame_ms = performance.now();
    if (s.first_full_render_ms === null && frame.players && frame.players.length >= this.expected_) {
      s.first_full_render_ms = performance.now();
    }
  }
}
