-- 0005: cycle_stats keeps every row; its index becomes (match_id) alone.
-- Nothing the manager serves reads the table by robot (no API route,
-- history kind or report reads it: it is raw data for timing studies), yet
-- every robot adds a row each cycle, a third of all the rows a match
-- writes, and the old index (match_id, side, unum, cycle) put each of them
-- into one of 22 leaf pages that every commit rewrote to the WAL. An index
-- on match_id grows at its right edge (one hot page a running match) and
-- still serves what needs the match: a match's rows for a study, and
-- deleting a match (ON DELETE CASCADE finds its rows through it).
DROP INDEX IF EXISTS cycle_stats_by_robot;
CREATE INDEX IF NOT EXISTS cycle_stats_by_match ON cycle_stats (match_id);
