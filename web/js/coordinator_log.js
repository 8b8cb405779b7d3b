// What the Coordinators reported, kept in bounded memory for the panels:
// utilities per robot over cycles, and the auction log (bids and awards).
// Rows come either from the stream's telemetry events or from the history
// endpoints (/utilities, /bids, /awards); both are normalised to the
// history rows' shape, with `robot` as "left-4". Single-threaded.

const kPerRobot = 1500;
const kAuction = 1000;
// A bid's reports by the team-mates arrive within a few cycles of each
// other; one entry gathers them (looking back at most kLookBack entries).
const kHeardWithin = 3;
const kLookBack = 60;
export const kSeriesPoints = 300;

export const target_key = (row) => `${row.what} ${row.target}`;

export class CoordinatorLog {
  constructor() {
    this.utilities_ = new Map();
    this.auction_ = [];
  }

  // from_telemetry(robot, event) takes a stream telemetry event; returns
  // true when it was a utility, bid or award.
  from_telemetry(robot, event) {
    const cycle = event.cycle;
    switch (event.event) {
      case 'utility':
        this.add_utility({ cycle, robot, what: event.what, target: event.target, utility: event.utility,
          wire: event.wire });
        return true;
      case 'bid':
        this.add_bid({ cycle, robot, task: event.task, bidder: event.unum, utility: event.utility, own: event.own });
        return true;
      case 'award':
        this.add_award({ cycle, robot, task: event.task, assignees: event.assignees || [],
          reassigned: !!event.reassigned, self: !!event.self });
        return true;
      default:
        return false;
    }
  }

  add_utility(row) {
    let rows = this.utilities_.get(row.robot);
    if (!rows) {
      rows = [];
      this.utilities_.set(row.robot, rows);
    }
    rows.push(row);
    if (rows.length > kPerRobot) rows.splice(0, rows.length - kPerRobot);
  }

  // add_bid(row) files one robot's report of a bid it heard. Every
  // team-mate reports the same bid (11 rows per bid), so the log keeps one
  // entry per bid — side, task, bidder and utility, heard within
  // kHeardWithin cycles of its first report — with who heard it
  // (`heard_by`, the unums, the bidder's own report excluded).
  add_bid(row) {
    const side = String(row.robot).split('-')[0];
    const hearer = Number(String(row.robot).split('-')[1]);
    const entry = this.find_recent_(row.cycle, (e) => e.type === 'bid' && e.side === side && e.task === row.task
      && e.bidder === row.bidder && e.utility === row.utility);
    if (entry) {
      if (hearer !== row.bidder && !entry.heard_by.includes(hearer)) {
        entry.heard_by.push(hearer);
        entry.heard_by.sort((a, b) => a - b);
      }
      return;
    }
    this.push_auction_({ type: 'bid', cycle: row.cycle, side, task: row.task, bidder: row.bidder,
      utility: row.utility, heard_by: hearer === row.bidder ? [] : [hearer] });
  }

  // add_award(row) files one robot's report of an award: as with bids,
  // each team-mate reports it, so one entry per award (side, task,
  // assignees, reassigned, within kHeardWithin cycles) lists who reported
  // it (`reported_by`, unums).
  add_award(row) {
    const [side, unum] = String(row.robot).split('-');
    const reporter = Number(unum);
    const assignees = (row.assignees || []).join(',');
    const entry = this.find_recent_(row.cycle, (e) => e.type === 'award' && e.side === side && e.task === row.task
      && e.assignees.join(',') === assignees && e.reassigned === !!row.reassigned);
    if (entry) {
      if (!entry.reported_by.includes(reporter)) {
        entry.reported_by.push(reporter);
        entry.reported_by.sort((a, b) => a - b);
      }
      return;
    }
    this.push_auction_({ type: 'award', cycle: row.cycle, side, task: row.task, assignees: row.assignees || [],
      reassigned: !!row.reassigned, reported_by: [reporter] });
  }

  // add_history(utilities, bids, awards) files rows of the history
  // endpoints (/utilities, /bids, /awards), the auction rows in cycle
  // order; returns this log.
  add_history(utilities, bids, awards) {
    for (const row of utilities) this.add_utility(row);
    const auction = [...bids.map((r) => ({ ...r, type: 'bid' })), ...awards.map((r) => ({ ...r, type: 'award' }))]
      .sort((a, b) => a.cycle - b.cycle);
    for (const row of auction) (row.type === 'bid' ? this.add_bid(row) : this.add_award(row));
    return this;
  }

  // find_recent_(cycle, same) is the newest of the last kLookBack entries
  // that `same` accepts and began within kHeardWithin cycles of `cycle`.
  find_recent_(cycle, same) {
    const look_back = Math.max(0, this.auction_.length - kLookBack);
    for (let i = this.auction_.length - 1; i >= look_back; i -= 1) {
      const entry = this.auction_[i];
      if (Math.abs(cycle - entry.cycle) <= kHeardWithin && same(entry)) return entry;
    }
    return null;
  }

  push_auction_(row) {
    this.auction_.push(row);
    if (this.auction_.length > kAuction) this.auction_.splice(0, this.auction_.length - kAuction);
  }

  // last_utility(robot) is the robot's newest utility row, or null.
  last_utility(robot) {
    const rows = this.utilities_.get(robot);
    return rows && rows.length ? rows[rows.length - 1] : null;
  }

  // targets(side) lists the "what target" keys the side's robots rated.
  targets(side) {
    const keys = new Set();
    for (const [robot, rows] of this.utilities_) {
      if (robot.startsWith(`${side}-`)) for (const row of rows) keys.add(target_key(row));
    }
    return [...keys].sort();
  }

  // series(side, key) → one series per robot of `side`: its utility for the
  // target `key` per cycle, or with key '' its best utility of any target.
  // At most kSeriesPoints points each (evenly thinned).
  series(side, key) {
    const out = [];
    const robots = [...this.utilities_.keys()].filter((r) => r.startsWith(`${side}-`))
      .sort((a, b) => Number(a.split('-')[1]) - Number(b.split('-')[1]));
    for (const robot of robots) {
      const best = new Map();
      for (const row of this.utilities_.get(robot)) {
        if (key && target_key(row) !== key) continue;
        const old = best.get(row.cycle);
        if (old === undefined || row.utility > old) best.set(row.cycle, row.utility);
      }
      let points = [...best.entries()].sort((a, b) => a[0] - b[0]);
      if (points.length > kSeriesPoints) {
        const stride = points.length / kSeriesPoints;
        points = Array.from({ length: kSeriesPoints }, (_, i) => points[Math.floor(i * stride)]);
      }
      if (points.length) out.push({ label: robot, points });
    }
    return out;
  }

  // auction(task) → bids and awards newest first, of one task id or all.
  auction(task = null) {
    const rows = task === null ? this.auction_ : this.auction_.filter((r) => r.task === task);
    return rows.slice().reverse();
  }

  // auction_tasks() lists the task ids the auction log mentions.
  auction_tasks() {
    return [...new Set(this.auction_.map((r) => r.task))].sort((a, b) => a - b);
  }
}
