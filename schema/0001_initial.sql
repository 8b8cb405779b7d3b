-- 0001: matches, robots and their process runs, events, tasks, and the
-- Coordinator telemetry (utilities, bids, awards, messages, cycle stats).
-- Never edit this file once released: add 0002_*.sql instead.

-- One row per match. The two teams are columns (a team exists per match side
-- only); config is the normalised create body as JSON, with the chosen seed.
CREATE TABLE matches (
  id                 INTEGER PRIMARY KEY,
  status             TEXT    NOT NULL DEFAULT 'starting'
                     CHECK (status IN ('starting','running','finished','failed','aborted','stopped')),
  created_at         TEXT    NOT NULL,
  started_at         TEXT,
  ended_at           TEXT,
  config             TEXT    NOT NULL,
  seed               INTEGER NOT NULL,
  left_name          TEXT    NOT NULL,
  left_architecture  TEXT    NOT NULL,
  left_score         INTEGER NOT NULL DEFAULT 0,
  right_name         TEXT    NOT NULL,
  right_architecture TEXT    NOT NULL,
  right_score        INTEGER NOT NULL DEFAULT 0,
  cycle              INTEGER NOT NULL DEFAULT 0,
  play_mode          TEXT    NOT NULL DEFAULT 'before_kick_off',
  error              TEXT,
  player_port        INTEGER,
  trainer_port       INTEGER,
  coach_port         INTEGER,
  -- telemetry lines the manager's bounded queue dropped for this match
  telemetry_dropped  INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX matches_by_status ON matches (status, id);
CREATE INDEX matches_by_left   ON matches (left_name, id);
CREATE INDEX matches_by_right  ON matches (right_name, id);

-- One row per robot slot (match, side, unum): its current process and the
-- telemetry counters the count check needs.
CREATE TABLE robots (
  match_id          INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  side              TEXT    NOT NULL CHECK (side IN ('left','right')),
  unum              INTEGER NOT NULL CHECK (unum BETWEEN 1 AND 11),
  team              TEXT    NOT NULL,
  goalie            INTEGER NOT NULL DEFAULT 0,
  state             TEXT    NOT NULL DEFAULT 'starting'
                    CHECK (state IN ('starting','running','exited','killed')),
  pid               INTEGER,
  restarts          INTEGER NOT NULL DEFAULT 0,
  killed_by_request INTEGER NOT NULL DEFAULT 0,
  exit_code         INTEGER,
  exit_signal       INTEGER,
  exit_cycle        INTEGER,
  last_cycle        INTEGER NOT NULL DEFAULT 0,
  task              INTEGER,
  stamina           REAL,
  lines_received    INTEGER NOT NULL DEFAULT 0,  -- telemetry lines stored (bad ones included)
  bad_lines         INTEGER NOT NULL DEFAULT 0,  -- lines that were not telemetry JSON
  manager_dropped   INTEGER NOT NULL DEFAULT 0,  -- lines the manager's queue dropped
  PRIMARY KEY (match_id, side, unum)
) WITHOUT ROWID;

-- One row per process started for a robot slot, with the counts that
-- process reported itself (telemetry_overflow, cycle_stats, telemetry_end).
CREATE TABLE robot_runs (
  id                INTEGER PRIMARY KEY,
  match_id          INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  side              TEXT    NOT NULL,
  unum              INTEGER NOT NULL,
  pid               INTEGER NOT NULL,
  started_at        TEXT    NOT NULL,
  started_cycle     INTEGER NOT NULL,
  ended_at          TEXT,
  exit_code         INTEGER,
  exit_signal       INTEGER,
  exit_cycle        INTEGER,
  killed_by_request INTEGER NOT NULL DEFAULT 0,
  agent_sent        INTEGER,                     -- telemetry_end.sent; NULL: no telemetry_end
  agent_dropped     INTEGER NOT NULL DEFAULT 0   -- the agent's own drops, latest report
);
CREATE INDEX robot_runs_by_robot ON robot_runs (match_id, side, unum, id);

-- Match history: goals, play modes, process events, replans, plays,
-- control errors, overflow reports, bad telemetry lines. side/unum are NULL
-- for match-wide events; data is a JSON object.
CREATE TABLE events (
  id       INTEGER PRIMARY KEY,
  match_id INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  cycle    INTEGER NOT NULL,
  side     TEXT,
  unum     INTEGER,
  kind     TEXT    NOT NULL,
  data     TEXT    NOT NULL DEFAULT '{}'
);
CREATE INDEX events_by_cycle ON events (match_id, cycle, id);
CREATE INDEX events_by_kind  ON events (match_id, kind, cycle, id);
CREATE INDEX events_by_robot ON events (match_id, side, unum, cycle, id);

-- Injected tasks. The id is unique per match (left 1..49, right 51..99), so
-- /tasks/{id} needs no side. status and the fields after it follow the
-- latest task_state any robot of the side reported.
CREATE TABLE tasks (
  match_id        INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  id              INTEGER NOT NULL,
  side            TEXT    NOT NULL CHECK (side IN ('left','right')),
  kind            TEXT    NOT NULL,
  params          TEXT    NOT NULL DEFAULT '{}',
  priority        INTEGER NOT NULL DEFAULT 0,
  deadline_cycles INTEGER NOT NULL DEFAULT 0,
  robots_needed   INTEGER NOT NULL DEFAULT 1,
  robot           TEXT,
  status          TEXT    NOT NULL DEFAULT 'queued',
  status_cycle    INTEGER NOT NULL,
  assignees       TEXT    NOT NULL DEFAULT '[]',
  created_cycle   INTEGER NOT NULL,
  awarded_cycle   INTEGER,
  ended_cycle     INTEGER,
  reassignments   INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY (match_id, id)
) WITHOUT ROWID;
CREATE INDEX tasks_by_side ON tasks (match_id, side, status);

-- Every task_state a robot reported (unum NULL: the manager's own change,
-- e.g. a cancel).
CREATE TABLE task_events (
  id         INTEGER PRIMARY KEY,
  match_id   INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  task       INTEGER NOT NULL,
  side       TEXT    NOT NULL,
  unum       INTEGER,
  cycle      INTEGER NOT NULL,
  from_state TEXT,
  to_state   TEXT    NOT NULL,
  assignees  TEXT    NOT NULL DEFAULT '[]',
  reassigned INTEGER NOT NULL DEFAULT 0,
  reason     TEXT    NOT NULL DEFAULT ''
);
CREATE INDEX task_events_by_task ON task_events (match_id, task, cycle, id);

CREATE TABLE utilities (
  id       INTEGER PRIMARY KEY,
  match_id INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  cycle    INTEGER NOT NULL,
  side     TEXT    NOT NULL,
  unum     INTEGER NOT NULL,
  what     TEXT    NOT NULL,
  target   INTEGER NOT NULL,
  utility  REAL    NOT NULL,
  wire     INTEGER NOT NULL
);
CREATE INDEX utilities_by_cycle ON utilities (match_id, cycle, id);
CREATE INDEX utilities_by_robot ON utilities (match_id, side, unum, cycle, id);

CREATE TABLE bids (
  id       INTEGER PRIMARY KEY,
  match_id INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  cycle    INTEGER NOT NULL,
  side     TEXT    NOT NULL,
  unum     INTEGER NOT NULL,
  task     INTEGER NOT NULL,
  bidder   INTEGER NOT NULL,
  utility  REAL    NOT NULL,
  own      INTEGER NOT NULL
);
CREATE INDEX bids_by_cycle ON bids (match_id, cycle, id);
CREATE INDEX bids_by_robot ON bids (match_id, side, unum, cycle, id);

CREATE TABLE awards (
  id         INTEGER PRIMARY KEY,
  match_id   INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  cycle      INTEGER NOT NULL,
  side       TEXT    NOT NULL,
  unum       INTEGER NOT NULL,
  task       INTEGER NOT NULL,
  assignees  TEXT    NOT NULL,
  reassigned INTEGER NOT NULL,
  self       INTEGER NOT NULL
);
CREATE INDEX awards_by_cycle ON awards (match_id, cycle, id);
CREATE INDEX awards_by_robot ON awards (match_id, side, unum, cycle, id);
CREATE INDEX awards_by_task  ON awards (match_id, side, task, cycle);

-- say (direction 'sent'), heard ('heard', from_unum set, layer NULL) and
-- blocked ('blocked').
CREATE TABLE messages (
  id        INTEGER PRIMARY KEY,
  match_id  INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  cycle     INTEGER NOT NULL,
  side      TEXT    NOT NULL,
  unum      INTEGER NOT NULL,
  direction TEXT    NOT NULL CHECK (direction IN ('sent','heard','blocked')),
  layer     TEXT,
  kind      TEXT    NOT NULL,
  text      TEXT    NOT NULL,
  from_unum INTEGER
);
CREATE INDEX messages_by_cycle ON messages (match_id, cycle, id);
CREATE INDEX messages_by_robot ON messages (match_id, side, unum, cycle, id);

-- messages counted per side, layer and direction, kept by the writer in the
-- batch that stores the rows (the summary reads these). A heard message
-- counts under the layer of the say it repeats, else under 'unknown'.
CREATE TABLE message_counts (
  match_id  INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  side      TEXT    NOT NULL,
  layer     TEXT    NOT NULL,
  direction TEXT    NOT NULL CHECK (direction IN ('sent','heard','blocked')),
  count     INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY (match_id, side, layer, direction)
) WITHOUT ROWID;

-- Per robot per cycle decision time (cycle_stats), for timing studies.
CREATE TABLE cycle_stats (
  match_id    INTEGER NOT NULL REFERENCES matches (id) ON DELETE CASCADE,
  side        TEXT    NOT NULL,
  unum        INTEGER NOT NULL,
  cycle       INTEGER NOT NULL,
  decision_us INTEGER NOT NULL
);
CREATE INDEX cycle_stats_by_robot ON cycle_stats (match_id, side, unum, cycle);
