// The pitch drawn to scale on a <canvas>: lines, goals, penalty and goal
// areas, centre circle, robots (number, body direction, goalie ring; left
// team circles, right team squares) and the ball. Coordinates are the
// simulator's global frame in metres: origin at the centre spot, +x towards
// the right goal, +y towards the bottom touch line. The static markings are
// drawn once into an offscreen canvas and copied on each draw, so drawing a
// frame costs one copy plus 23 small shapes. Owned by the live page; not
// shared between pages.

import { kOkabeIto, kTeamColor } from './palette.js';

// rcssserver's fixed pitch constants (docs/geometry.md).
const kHalfLength = 52.5;
const kHalfWidth = 34.0;
const kMargin = 5.0;
const kGoalWidth = 14.02;
const kGoalDepth = 2.44;
const kPenaltyLength = 16.5;
const kPenaltyWidth = 40.32;
const kGoalAreaLength = 5.5;
const kGoalAreaWidth = 18.32;
const kCircleRadius = 9.15;
const kPenaltySpot = 11.0;
const kCornerArc = 1.0;

export const kWorldWidth = 2 * (kHalfLength + kMargin);
export const kWorldHeight = 2 * (kHalfWidth + kMargin);

export class Pitch {
  // canvas: the element to draw on; it keeps the world's aspect ratio and
  // follows its CSS width (resize() after layout changes).
  constructor(canvas) {
    this.canvas_ = canvas;
    this.ctx_ = canvas.getContext('2d', { alpha: false });
    this.background_ = document.createElement('canvas');
    this.frame_ = null;
    this.selected_ = null;
    this.marker_ = null;
    this.scale_ = 1;
    this.ratio_ = 1;
    this.resize();
  }

  // resize() matches the backing store to the CSS size and device pixel
  // ratio, and redraws the markings.
  resize() {
    const css_width = Math.max(320, this.canvas_.clientWidth || 800);
    this.ratio_ = window.devicePixelRatio || 1;
    this.scale_ = css_width / kWorldWidth;
    const width = Math.round(css_width * this.ratio_);
    const height = Math.round(kWorldHeight * this.scale_ * this.ratio_);
    for (const c of [this.canvas_, this.background_]) {
      c.width = width;
      c.height = height;
    }
    this.canvas_.style.height = `${Math.round(kWorldHeight * this.scale_)}px`;
    this.draw_markings_();
    this.draw();
  }

  // to_px / to_world convert between world metres and CSS pixels.
  to_px(x, y) {
    return [(x + kHalfLength + kMargin) * this.scale_, (y + kHalfWidth + kMargin) * this.scale_];
  }

  to_world(px, py) {
    return [px / this.scale_ - kHalfLength - kMargin, py / this.scale_ - kHalfWidth - kMargin];
  }

  robot_radius_px() {
    return Math.max(7, 1.1 * this.scale_);
  }

  set_frame(frame) {
    this.frame_ = frame;
  }

  // select(id) highlights robot "left-7" (null: none).
  select(id) {
    this.selected_ = id;
  }

  // mark(x, y) shows where the last task was injected (null clears it).
  mark(point) {
    this.marker_ = point;
  }

  // hit(px, py) → {robot: "left-7"} for the robot under a CSS-pixel point,
  // else {x, y} in world metres, clamped to the pitch and its margin.
  hit(px, py) {
    const players = this.frame_?.players || [];
    const reach = this.robot_radius_px() + 3;
    let best = null;
    let best_d = reach;
    for (const p of players) {
      const [rx, ry] = this.to_px(p.x, p.y);
      const d = Math.hypot(rx - px, ry - py);
      if (d <= best_d) {
        best = p;
        best_d = d;
      }
    }
    if (best) return { robot: `${best.side}-${best.unum}` };
    const [x, y] = this.to_world(px, py);
    const clamp = (v, limit) => Math.max(-limit, Math.min(limit, v));
    return { x: clamp(x, kHalfLength + kMargin), y: clamp(y, kHalfWidth + kMargin) };
  }

  draw_markings_() {
    const ctx = this.background_.getContext('2d');
    const s = this.scale_ * this.ratio_;
    ctx.setTransform(s, 0, 0, s, (kHalfLength + kMargin) * s, (kHalfWidth + kMargin) * s);
    ctx.fillStyle = '#2f5d3a';
    ctx.fillRect(-kHalfLength - kMargin, -kHalfWidth - kMargin, kWorldWidth, kWorldHeight);
    ctx.fillStyle = '#346841';
    for (let i = 0; i < 10; i += 2) {
      ctx.fillRect(-kHalfLength + i * 10.5, -kHalfWidth, 10.5, 2 * kHalfWidth);
    }
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 0.25;
    ctx.strokeRect(-kHalfLength, -kHalfWidth, 2 * kHalfLength, 2 * kHalfWidth);
    ctx.beginPath();
    ctx.moveTo(0, -kHalfWidth);
    ctx.lineTo(0, kHalfWidth);
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(0, 0, kCircleRadius, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.fillStyle = '#ffffff';
    const spot = (x) => { ctx.beginPath(); ctx.arc(x, 0, 0.3, 0, 2 * Math.PI); ctx.fill(); };
    spot(0);
    for (const dir of [-1, 1]) {
      const line = dir * kHalfLength;
      ctx.strokeRect(dir < 0 ? line : line - kPenaltyLength, -kPenaltyWidth / 2, kPenaltyLength, kPenaltyWidth);
      ctx.strokeRect(dir < 0 ? line : line - kGoalAreaLength, -kGoalAreaWidth / 2, kGoalAreaLength, kGoalAreaWidth);
      spot(dir * (kHalfLength - kPenaltySpot));
      ctx.fillStyle = '#d9d9d9';
      ctx.fillRect(dir < 0 ? line - kGoalDepth : line, -kGoalWidth / 2, kGoalDepth, kGoalWidth);
      ctx.strokeRect(dir < 0 ? line - kGoalDepth : line, -kGoalWidth / 2, kGoalDepth, kGoalWidth);
      ctx.fillStyle = '#ffffff';
    }
    // Corner arcs: the quarter circle that faces the pitch from each corner.
    for (const [sx, sy, start] of [[1, 1, Math.PI], [-1, 1, 1.5 * Math.PI], [-1, -1, 0], [1, -1, 0.5 * Math.PI]]) {
      ctx.beginPath();
      ctx.arc(sx * kHalfLength, sy * kHalfWidth, kCornerArc, start, start + Math.PI / 2);
      ctx.stroke();
    }
  }

  // draw() paints the markings and the current frame.
  draw() {
    const ctx = this.ctx_;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.background_, 0, 0);
    ctx.setTransform(this.ratio_, 0, 0, this.ratio_, 0, 0);
    if (this.marker_) this.draw_marker_(ctx);
    const frame = this.frame_;
    if (!frame) return;
    const r = this.robot_radius_px();
    ctx.font = `bold ${Math.round(r * 1.1)}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    for (const p of frame.players) this.draw_robot_(ctx, p, r);
    if (frame.ball) {
      const [bx, by] = this.to_px(frame.ball.x, frame.ball.y);
      ctx.beginPath();
      ctx.arc(bx, by, Math.max(4, r * 0.45), 0, 2 * Math.PI);
      ctx.fillStyle = '#ffffff';
      ctx.fill();
      ctx.lineWidth = 2;
      ctx.strokeStyle = kOkabeIto.black;
      ctx.stroke();
    }
  }

  draw_marker_(ctx) {
    const [mx, my] = this.to_px(this.marker_.x, this.marker_.y);
    ctx.strokeStyle = kOkabeIto.yellow;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(mx - 6, my - 6);
    ctx.lineTo(mx + 6, my + 6);
    ctx.moveTo(mx + 6, my - 6);
    ctx.lineTo(mx - 6, my + 6);
    ctx.stroke();
    if (this.marker_.radius) {
      ctx.setLineDash([4, 3]);
      ctx.beginPath();
      ctx.arc(mx, my, this.marker_.radius * this.scale_, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }

  draw_robot_(ctx, p, r) {
    const [x, y] = this.to_px(p.x, p.y);
    const id = `${p.side}-${p.unum}`;
    const body = ((p.body || 0) * Math.PI) / 180;
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 2.5;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + Math.cos(body) * r * 2, y + Math.sin(body) * r * 2);
    ctx.stroke();
    ctx.fillStyle = kTeamColor[p.side] || kOkabeIto.purple;
    ctx.beginPath();
    if (p.side === 'right') ctx.rect(x - r * 0.9, y - r * 0.9, r * 1.8, r * 1.8);
    else ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.lineWidth = 1.5;
    ctx.stroke();
    if (p.goalie) {
      ctx.lineWidth = 2;
      ctx.strokeStyle = kOkabeIto.black;
      ctx.beginPath();
      ctx.arc(x, y, r + 3, 0, 2 * Math.PI);
      ctx.stroke();
    }
    if (id === this.selected_) {
      ctx.lineWidth = 3;
      ctx.strokeStyle = kOkabeIto.yellow;
      ctx.beginPath();
      ctx.arc(x, y, r + 6, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.fillStyle = p.side === 'right' ? kOkabeIto.black : '#ffffff';
    ctx.fillText(String(p.unum), x, y + 0.5);
  }
}
