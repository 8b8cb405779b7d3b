#include "server/experiment/bundle_import.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <exception>
#include <limits>
#include <map>
#include <system_error>
#include <utility>
#include <variant>

#include <SQLiteCpp/Statement.h>

#include "server/api/field_reader.hpp"
#include "server/experiment/bundle_manifest.hpp"
#include "server/experiment/experiment_store.hpp"
#include "server/experiment/plan.hpp"
#include "server/store/database.hpp"
#include "server/store/migrations.hpp"
#include "server/store/recorder.hpp"

namespace hamr::server::experiment {

using nlohmann::json;
using api::ApiError;

namespace {

// Rows copied per writer batch: a full game's history is some 10^5 rows,
// so one batch never holds the writer long.
constexpr int kRowsPerBatch = 20000;

ApiError bundle_invalid(const std::filesystem::path& path, const std::string& why) {
  return {400, "bundle.invalid", fmt::format("bundle {}: {}", path.string(), why), {}};
}

ApiError schema_mismatch(const std::filesystem::path& path, int version) {
  return {409, "bundle.schema_mismatch",
          fmt::format("bundle {} has schema version {}, this manager's is {}: import it with a "
                      "manager of the version that wrote it",
                      path.string(), version, store::latest_schema_version()),
          {}};
}

ApiError plan_mismatch(std::string message) {
  return {409, "bundle.plan_mismatch", std::move(message), {}};
}

std::string utc_now() {
  const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", now);
}

// One SQLite value, copied from a bundle row into the manager's database.
using Value = std::variant<std::monostate, std::int64_t, double, std::string, std::vector<char>>;
using Row = std::vector<Value>;

Value read_value(const SQLite::Column& column) {
  if (column.isInteger()) {
    return column.getInt64();
  }
  if (column.isFloat()) {
    return column.getDouble();
  }
  if (column.isText()) {
    return column.getString();
  }
  if (column.isBlob()) {
    const auto* bytes = static_cast<const char*>(column.getBlob());
    return std::vector<char>(bytes, bytes + column.getBytes());
  }
  return std::monostate{};
}

void bind_value(SQLite::Statement& statement, int index, const Value& value) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          statement.bind(index);
        } else if constexpr (std::is_same_v<T, std::vector<char>>) {
          statement.bind(index, v.data(), static_cast<int>(v.size()));
        } else {
          statement.bind(index, v);
        }
      },
      value);
}

// A table of one match's history: its columns as copied (a rowid alias
// `id` left out, so the manager numbers the rows anew) and where match_id
// is among them.
struct MatchTable {
  std::string name;
  std::vector<std::string> columns;
  std::size_t match_column = 0;
  bool has_rowid = true;
};

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) {
    text += text.empty() ? name : ", " + name;
  }
  return text;
}

// The tables with a match_id column, but experiment_games (whose rows are
// the games, merged apart), in the bundle's schema — the manager's, as the
// schema versions are equal.
std::vector<MatchTable> match_tables(SQLite::Database& db) {
  std::vector<MatchTable> tables;
  SQLite::Statement list(db,
                         "SELECT name, sql FROM sqlite_master WHERE type = 'table' AND "
                         "name NOT LIKE 'sqlite_%' AND name NOT IN ('matches', "
                         "'experiment_games') ORDER BY name");
  while (list.executeStep()) {
    MatchTable table{list.getColumn(0).getString(), {}, 0, true};
    table.has_rowid = list.getColumn(1).getString().find("WITHOUT ROWID") == std::string::npos;
    SQLite::Statement info(db, fmt::format("PRAGMA table_info(\"{}\")", table.name));
    bool match_column = false;
    while (info.executeStep()) {
      const std::string column = info.getColumn(1).getString();
      const bool rowid_alias = table.has_rowid && info.getColumn(5).getInt() == 1 &&
                               info.getColumn(2).getString() == "INTEGER";
      if (rowid_alias) {
        continue;
      }
      if (column == "match_id") {
        match_column = true;
        table.match_column = table.columns.size();
      }
      table.columns.push_back(column);
    }
    if (match_column) {
      tables.push_back(std::move(table));
    }
  }
  return tables;
}

// A game row of experiment_games.
struct GameRow {
  std::string state;
  std::optional<std::int64_t> match;
  Row outcome;  // attempts, studied_score, opponent_score, goal_diff, cycles, summary
};

// A bundle opened and checked.
struct OpenBundle {
  std::filesystem::path path;
  BundleManifest manifest;
  store::Database db;
  Plan plan;
  std::map<std::pair<int, int>, GameRow> games;
};

tl::expected<OpenBundle, ApiError> open_bundle(const std::filesystem::path& path) {
  auto manifest = read_manifest(path);
  if (!manifest) {
    return tl::make_unexpected(bundle_invalid(path, manifest.error()));
  }
  if (manifest->schema_version != store::latest_schema_version()) {
    return tl::make_unexpected(schema_mismatch(path, manifest->schema_version));
  }
  const auto file = path / kBundleDatabase;
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    return tl::make_unexpected(bundle_invalid(path, fmt::format("no {}", kBundleDatabase)));
  }
  auto db = store::Database::open(file.string(), store::Database::Mode::Read);
  if (!db) {
    if (db.error().code == store::kSchemaTooNew) {
      return tl::make_unexpected(schema_mismatch(path, manifest->schema_version + 1));
    }
    return tl::make_unexpected(bundle_invalid(path, db.error().message));
  }
  try {
    const int version = db->sqlite().execAndGet("PRAGMA user_version").getInt();
    if (version != store::latest_schema_version()) {
      return tl::make_unexpected(schema_mismatch(path, version));
    }
    SQLite::Statement experiments(db->sqlite(), "SELECT id, plan FROM experiments");
    std::optional<std::pair<std::int64_t, json>> stored;
    while (experiments.executeStep()) {
      if (stored) {
        return tl::make_unexpected(bundle_invalid(path, "holds more than one experiment"));
      }
      stored.emplace(experiments.getColumn(0).getInt64(),
                     json::parse(experiments.getColumn(1).getString(), nullptr, false));
    }
    if (!stored) {
      return tl::make_unexpected(bundle_invalid(path, "holds no experiment"));
    }
    if (plan_digest(stored->second) != manifest->plan_digest) {
      return tl::make_unexpected(bundle_invalid(
          path, "its database holds another plan than the one its manifest names"));
    }
    auto plan = parse_plan_document(stored->second, "plan", 0, 1);
    if (!plan) {
      return tl::make_unexpected(
          bundle_invalid(path, "its plan is not valid here: " + plan.error().message));
    }
    OpenBundle bundle{path, std::move(*manifest), std::move(*db), std::move(*plan), {}};
    SQLite::Statement games(bundle.db.sqlite(),
                            "SELECT arm, game, state, match_id, attempts, studied_score, "
                            "opponent_score, goal_diff, cycles, summary FROM experiment_games "
                            "WHERE experiment_id = ?");
    games.bind(1, stored->first);
    while (games.executeStep()) {
      GameRow row{games.getColumn(2).getString(), std::nullopt, {}};
      if (!games.getColumn(3).isNull()) {
        row.match = games.getColumn(3).getInt64();
      }
      for (int c = 4; c < 10; ++c) {
        row.outcome.push_back(read_value(games.getColumn(c)));
      }
      bundle.games.emplace(std::pair{games.getColumn(0).getInt(), games.getColumn(1).getInt()},
                           std::move(row));
    }
    for (const auto& [arm, game] : bundle.manifest.games) {
      if (bundle.games.count({arm, game}) == 0) {
        return tl::make_unexpected(bundle_invalid(
            path, fmt::format("its manifest names game {} of arm {}, its database does not",
                              game, arm)));
      }
    }
    return bundle;
  } catch (const std::exception& e) {
    return tl::make_unexpected(bundle_invalid(path, e.what()));
  }
}

// Work on the writer, committed before the caller goes on; an exception or
// a rolled-back batch as a StoreError.
template <class F>
auto on_writer(store::TelemetryWriter& writer, F&& work)
    -> std::invoke_result_t<F&, store::Recorder&> {
  try {
    return writer.call(std::forward<F>(work)).get();
  } catch (const std::exception& e) {
    return tl::make_unexpected(store::StoreError{store::kInternal, e.what()});
  }
}

// Where the bundle's games go: an experiment of the manager's database.
struct Target {
  std::int64_t id = 0;
  bool created = false;
};

// Finds (or records) the target experiment; runs on the writer.
tl::expected<Target, ApiError> find_target(store::Database& db, const Plan& plan,
                                           const std::string& digest,
                                           std::optional<std::int64_t> named) {
  const auto check = [](std::int64_t id, const std::string& status) -> tl::expected<Target, ApiError> {
    if (status == "running") {
      return tl::make_unexpected(ApiError::conflict(
          "experiment.running",
          fmt::format("experiment {} is running here: its own runner plays those games; import "
                      "once it is over",
                      id)));
    }
    return Target{id, false};
  };
  if (named) {
    SQLite::Statement row(db.sqlite(), "SELECT status, plan FROM experiments WHERE id = ?");
    row.bind(1, *named);
    if (!row.executeStep()) {
      return tl::make_unexpected(
          ApiError::not_found(kExperimentNotFound, fmt::format("no experiment {}", *named)));
    }
    const std::string document = row.getColumn(1).getString();
    if (const auto theirs = plan_digest(json::parse(document, nullptr, false)); theirs != digest) {
      return tl::make_unexpected(plan_mismatch(fmt::format(
          "the bundles are of plan {} ({}), experiment {} of another ({})", plan.name, digest,
          *named, theirs)));
    }
    return check(*named, row.getColumn(0).getString());
  }
  SQLite::Statement rows(db.sqlite(), "SELECT id, status, plan FROM experiments ORDER BY id DESC");
  while (rows.executeStep()) {
    const std::string document = rows.getColumn(2).getString();
    if (plan_digest(json::parse(document, nullptr, false)) == digest) {
      return check(rows.getColumn(0).getInt64(), rows.getColumn(1).getString());
    }
  }
  rows.reset();
  auto id = writes::create(db, plan);
  if (!id) {
    return tl::make_unexpected(ApiError::from_store(id.error()));
  }
  // Not running: no runner plays it; finished once every game is in.
  SQLite::Statement stopped(db.sqlite(),
                            "UPDATE experiments SET status = 'stopped', ended_at = ? WHERE id = ?");
  stopped.bind(1, utc_now());
  stopped.bind(2, *id);
  stopped.exec();
  return Target{*id, true};
}

// Copies one match of `bundle` (the row, then its history table by table in
// batches) into the manager's database; its new id. On a failure the part
// copied is deleted again.
tl::expected<std::int64_t, std::string> copy_match(store::TelemetryWriter& writer,
                                                  OpenBundle& bundle,
                                                  const std::vector<MatchTable>& tables,
                                                  std::int64_t match) {
  SQLite::Database& source = bundle.db.sqlite();
  std::vector<std::string> match_columns;
  {
    SQLite::Statement info(source, "PRAGMA table_info(matches)");
    while (info.executeStep()) {
      if (info.getColumn(1).getString() != "id") {
        match_columns.push_back(info.getColumn(1).getString());
      }
    }
  }
  Row match_row;
  {
    SQLite::Statement row(source, fmt::format("SELECT {} FROM matches WHERE id = ?",
                                              joined(match_columns)));
    row.bind(1, match);
    if (!row.executeStep()) {
      return tl::make_unexpected(fmt::format("match {} is not in the bundle", match));
    }
    for (int c = 0; c < row.getColumnCount(); ++c) {
      match_row.push_back(read_value(row.getColumn(c)));
    }
  }
  const std::string placeholders = [&] {
    std::string text;
    for (std::size_t c = 0; c < match_columns.size(); ++c) {
      text += c == 0 ? "?" : ", ?";
    }
    return text;
  }();
  auto inserted = on_writer(writer, [&](store::Recorder& recorder) -> store::Result<std::int64_t> {
    auto& db = recorder.database();
    SQLite::Statement insert(db.sqlite(), fmt::format("INSERT INTO matches ({}) VALUES ({})",
                                                      joined(match_columns), placeholders));
    for (std::size_t c = 0; c < match_row.size(); ++c) {
      bind_value(insert, static_cast<int>(c) + 1, match_row[c]);
    }
    insert.exec();
    return db.sqlite().getLastInsertRowid();
  });
  if (!inserted) {
    return tl::make_unexpected(inserted.error().message);
  }
  const std::int64_t copy = *inserted;
  const auto forget = [&](const std::string& why) -> tl::expected<std::int64_t, std::string> {
    (void)on_writer(writer, [copy](store::Recorder& recorder) -> store::Result<void> {
      SQLite::Statement remove(recorder.database().sqlite(), "DELETE FROM matches WHERE id = ?");
      remove.bind(1, copy);
      remove.exec();
      return {};
    });
    return tl::make_unexpected(why);
  };
  try {
    for (const MatchTable& table : tables) {
      std::string marks;
      for (std::size_t c = 0; c < table.columns.size(); ++c) {
        marks += c == 0 ? "?" : ", ?";
      }
      const std::string insert_sql = fmt::format("INSERT INTO \"{}\" ({}) VALUES ({})", table.name,
                                                 joined(table.columns), marks);
      // Rowid tables in rowid order, batch after batch; the others (a few
      // rows a match) at once.
      std::int64_t after = -1;
      for (bool more = true; more;) {
        std::vector<Row> rows;
        SQLite::Statement read(
            source, table.has_rowid
                        ? fmt::format("SELECT rowid, {} FROM \"{}\" WHERE match_id = ? AND "
                                      "rowid > ? ORDER BY rowid LIMIT {}",
                                      joined(table.columns), table.name, kRowsPerBatch)
                        : fmt::format("SELECT 0, {} FROM \"{}\" WHERE match_id = ?",
                                      joined(table.columns), table.name));
        read.bind(1, match);
        if (table.has_rowid) {
          read.bind(2, after);
        }
        while (read.executeStep()) {
          after = read.getColumn(0).getInt64();
          Row row;
          for (int c = 1; c < read.getColumnCount(); ++c) {
            row.push_back(read_value(read.getColumn(c)));
          }
          row[table.match_column] = copy;
          rows.push_back(std::move(row));
        }
        more = table.has_rowid && rows.size() == static_cast<std::size_t>(kRowsPerBatch);
        if (rows.empty()) {
          break;
        }
        auto stored = on_writer(writer, [&](store::Recorder& recorder) -> store::Result<void> {
          SQLite::Statement insert(recorder.database().sqlite(), insert_sql);
          for (const Row& row : rows) {
            for (std::size_t c = 0; c < row.size(); ++c) {
              bind_value(insert, static_cast<int>(c) + 1, row[c]);
            }
            insert.exec();
            insert.reset();
            insert.clearBindings();
          }
          return {};
        });
        if (!stored) {
          return forget(fmt::format("{} of match {}: {}", table.name, match,
                                    stored.error().message));
        }
      }
    }
  } catch (const std::exception& e) {
    return forget(fmt::format("match {}: {}", match, e.what()));
  }
  return copy;
}

// Copies the game files of bundle match `from` to the manager's folder of
// match `to`; a failure is logged (the history is what the import is for).
void copy_match_files(const std::filesystem::path& bundle, std::int64_t from,
                      const std::filesystem::path& matches_dir, std::int64_t to) {
  if (matches_dir.empty()) {
    return;
  }
  const auto source = bundle / "matches" / std::to_string(from);
  std::error_code error;
  if (!std::filesystem::is_directory(source, error)) {
    return;
  }
  std::filesystem::create_directories(matches_dir, error);
  std::filesystem::copy(source, matches_dir / std::to_string(to),
                        std::filesystem::copy_options::recursive |
                            std::filesystem::copy_options::overwrite_existing,
                        error);
  if (error) {
    spdlog::warn("import: the files of {} not copied: {}", source.string(), error.message());
  }
}

}  // namespace

tl::expected<ImportRequest, ApiError> parse_import_request(const json& body) {
  if (!body.is_object()) {
    return tl::make_unexpected(
        ApiError::invalid({{"body", fmt::format("must be an object, not {}", body.type_name())}}));
  }
  std::vector<api::FieldError> errors;
  api::FieldReader reader(body, "", errors);
  reader.reject_unknown({"bundles", "experiment"});
  ImportRequest request;
  if (auto id = reader.integer("experiment", 1, std::numeric_limits<std::int64_t>::max())) {
    request.experiment = *id;
  }
  const json* bundles = reader.array("bundles");
  if (bundles == nullptr) {
    if (!reader.has("bundles")) {
      reader.fail("bundles", "required: the bundle directories to import");
    }
  } else if (bundles->empty() || bundles->size() > kMaxBundlesPerImport) {
    reader.fail("bundles", fmt::format("must list 1..{} bundles", kMaxBundlesPerImport));
  } else {
    for (std::size_t i = 0; i < bundles->size(); ++i) {
      const json& path = (*bundles)[i];
      const std::string field = fmt::format("bundles[{}]", i);
      if (!path.is_string() || path.get<std::string>().empty()) {
        errors.push_back({field, "must be a directory path"});
      } else if (!std::filesystem::path(path.get<std::string>()).is_absolute()) {
        errors.push_back({field, "must be an absolute path on the manager's machine"});
      } else {
        request.bundles.emplace_back(path.get<std::string>());
      }
    }
  }
  if (!errors.empty()) {
    return tl::make_unexpected(ApiError::invalid(std::move(errors)));
  }
  return request;
}

BundleImporter::BundleImporter(store::TelemetryWriter& writer, std::filesystem::path matches_dir)
    : writer_(writer), matches_dir_(std::move(matches_dir)) {}

tl::expected<json, ApiError> BundleImporter::import(const ImportRequest& request) {
  std::lock_guard lock(mutex_);
  // Every bundle checked before anything is written.
  std::vector<OpenBundle> bundles;
  for (const auto& path : request.bundles) {
    auto bundle = open_bundle(path);
    if (!bundle) {
      return tl::make_unexpected(bundle.error());
    }
    if (!bundles.empty() && bundle->manifest.plan_digest != bundles.front().manifest.plan_digest) {
      return tl::make_unexpected(plan_mismatch(fmt::format(
          "bundle {} is of plan {} ({}), bundle {} of plan {} ({}): import one plan at a time",
          path.string(), bundle->manifest.plan_name, bundle->manifest.plan_digest,
          bundles.front().path.string(), bundles.front().manifest.plan_name,
          bundles.front().manifest.plan_digest)));
    }
    bundles.push_back(std::move(*bundle));
  }
  const std::string digest = bundles.front().manifest.plan_digest;
  tl::expected<Target, ApiError> target = tl::make_unexpected(ApiError::internal("no target"));
  try {
    target = writer_
                 .call([&](store::Recorder& recorder) {
                   return find_target(recorder.database(), bundles.front().plan, digest,
                                      request.experiment);
                 })
                 .get();
  } catch (const std::exception& e) {
    return tl::make_unexpected(ApiError::internal(e.what()));
  }
  if (!target) {
    return tl::make_unexpected(target.error());
  }

  json reports = json::array();
  for (OpenBundle& bundle : bundles) {
    int imported = 0, already = 0, unplayed = 0;
    std::vector<MatchTable> tables;
    try {
      tables = match_tables(bundle.db.sqlite());
    } catch (const std::exception& e) {
      return tl::make_unexpected(bundle_invalid(bundle.path, e.what()));
    }
    for (const auto& key : bundle.manifest.games) {
      const GameRow& game = bundle.games.at(key);
      if (game.state == "pending" || game.state == "running") {
        ++unplayed;
        continue;
      }
      auto pending = on_writer(writer_, [&](store::Recorder& recorder) -> store::Result<bool> {
        SQLite::Statement row(recorder.database().sqlite(),
                              "SELECT state FROM experiment_games WHERE experiment_id = ? AND "
                              "arm = ? AND game = ?");
        row.bind(1, target->id);
        row.bind(2, key.first);
        row.bind(3, key.second);
        return row.executeStep() && row.getColumn(0).getString() == "pending";
      });
      if (!pending) {
        return tl::make_unexpected(ApiError::from_store(pending.error()));
      }
      if (!*pending) {
        ++already;
        continue;
      }
      std::optional<std::int64_t> copy;
      if (game.match) {
        auto copied = copy_match(writer_, bundle, tables, *game.match);
        if (!copied) {
          return tl::make_unexpected(ApiError::internal(
              fmt::format("bundle {}: {} ({} games imported before)", bundle.path.string(),
                          copied.error(), imported)));
        }
        copy = *copied;
        copy_match_files(bundle.path, *game.match, matches_dir_, *copy);
      }
      auto stored = on_writer(writer_, [&](store::Recorder& recorder) -> store::Result<void> {
        SQLite::Statement update(
            recorder.database().sqlite(),
            "UPDATE experiment_games SET state = ?, match_id = ?, attempts = ?, "
            "studied_score = ?, opponent_score = ?, goal_diff = ?, cycles = ?, summary = ? "
            "WHERE experiment_id = ? AND arm = ? AND game = ? AND state = 'pending'");
        update.bind(1, game.state);
        if (copy) {
          update.bind(2, *copy);
        } else {
          update.bind(2);
        }
        for (std::size_t c = 0; c < game.outcome.size(); ++c) {
          bind_value(update, static_cast<int>(c) + 3, game.outcome[c]);
        }
        update.bind(9, target->id);
        update.bind(10, key.first);
        update.bind(11, key.second);
        update.exec();
        return {};
      });
      if (!stored) {
        return tl::make_unexpected(ApiError::from_store(stored.error()));
      }
      ++imported;
    }
    reports.push_back({{"path", bundle.path.string()},
                       {"shard", bundle.manifest.shard},
                       {"of", bundle.manifest.of},
                       {"games", bundle.manifest.games.size()},
                       {"imported", imported},
                       {"already", already},
                       {"unplayed", unplayed}});
  }

  // Complete: finished (the first time only, so a repeated import keeps
  // its ended_at).
  auto finished = on_writer(writer_, [&](store::Recorder& recorder) -> store::Result<void> {
    SQLite::Statement update(
        recorder.database().sqlite(),
        "UPDATE experiments SET status = 'finished', ended_at = ? WHERE id = ? AND "
        "status != 'finished' AND NOT EXISTS (SELECT 1 FROM experiment_games WHERE "
        "experiment_id = experiments.id AND state IN ('pending', 'running'))");
    update.bind(1, utc_now());
    update.bind(2, target->id);
    update.exec();
    return {};
  });
  if (!finished) {
    return tl::make_unexpected(ApiError::from_store(finished.error()));
  }
  return json{{"experiment", target->id}, {"created", target->created}, {"bundles", reports}};
}

}  // namespace hamr::server::experiment
