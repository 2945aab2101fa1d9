#include "meniscus/storage/schema.hpp"

#include <sqlite3.h>

#include <array>
#include <string>
#include <string_view>

namespace meniscus::storage {
namespace {

// Migration 1: the whole schema of design.md, including the tables later features fill
// (acquisition, steady states, comparisons), so that they extend it rather than rewrite it.
// SI units, the unit in each column name; times are Unix milliseconds (`*_unix_ms`).
constexpr std::string_view kMigration1 = R"sql(
-- Grain materials (the solid phase of a sample).
CREATE TABLE materials (
  material_id            INTEGER PRIMARY KEY,
  name                   TEXT NOT NULL UNIQUE,
  density_kg_m3          REAL,
  diameter_m             REAL,
  diameter_std_over_mean REAL,
  young_modulus_pa       REAL,
  poisson_ratio          REAL,
  friction               REAL,
  restitution            REAL,
  notes                  TEXT NOT NULL DEFAULT ''
);

-- Interstitial liquids.
CREATE TABLE liquids (
  liquid_id           INTEGER PRIMARY KEY,
  name                TEXT NOT NULL UNIQUE,
  surface_tension_n_m REAL,
  viscosity_pa_s      REAL,
  density_kg_m3       REAL,
  contact_angle_deg   REAL,
  notes               TEXT NOT NULL DEFAULT ''
);

-- Shear cells (geometry of the rheometer's annular cell).
CREATE TABLE shear_cells (
  cell_id         INTEGER PRIMARY KEY,
  name            TEXT NOT NULL UNIQUE,
  geometry        TEXT NOT NULL DEFAULT 'annular',
  inner_radius_m  REAL NOT NULL,
  outer_radius_m  REAL NOT NULL,
  cell_json       TEXT NOT NULL DEFAULT '',  -- the cell file as given
  CHECK (outer_radius_m > inner_radius_m)
);

-- One rheometer experiment: the sample that was sheared and what was imposed.
CREATE TABLE experiment_runs (
  run_id                  INTEGER PRIMARY KEY,
  name                    TEXT NOT NULL DEFAULT '',
  status                  TEXT NOT NULL DEFAULT 'acquiring'
                            CHECK (status IN ('acquiring', 'finished', 'aborted')),
  cell_id                 INTEGER REFERENCES shear_cells (cell_id),
  material_id             INTEGER REFERENCES materials (material_id),
  liquid_id               INTEGER REFERENCES liquids (liquid_id),
  liquid_content          REAL,      -- V_liquid / V_solid
  grain_mass_kg           REAL,
  imposed_normal_force_n  REAL,
  imposed_rotation_rad_s  REAL,
  sample_json             TEXT NOT NULL DEFAULT '',  -- the sample file as given
  source_file             TEXT NOT NULL DEFAULT '',
  source_format           TEXT NOT NULL DEFAULT '',
  source_sha256           TEXT NOT NULL DEFAULT '',
  started_unix_ms         INTEGER NOT NULL,
  finished_unix_ms        INTEGER
);

-- Instrument samples as read (converted to SI), one per sequence number of the run.
CREATE TABLE raw_samples (
  run_id                INTEGER NOT NULL REFERENCES experiment_runs (run_id) ON DELETE CASCADE,
  seq                   INTEGER NOT NULL,
  time_s                REAL NOT NULL,
  torque_nm             REAL,
  normal_force_n        REAL,
  gap_m                 REAL,
  rotation_rad_s        REAL,
  deflection_angle_rad  REAL,
  temperature_c         REAL,
  instrument_status     TEXT NOT NULL DEFAULT '',  -- quality flags such as Dy_auto, kept as data
  source_line           INTEGER,
  received_unix_ms      INTEGER NOT NULL,
  UNIQUE (run_id, seq)  -- at-least-once on the wire, exactly once here
);

-- Rheology derived from each raw sample (physics.md Eq. 4-8).
CREATE TABLE derived_samples (
  run_id            INTEGER NOT NULL REFERENCES experiment_runs (run_id) ON DELETE CASCADE,
  seq               INTEGER NOT NULL,
  time_s            REAL NOT NULL,
  shear_stress_pa   REAL,
  normal_stress_pa  REAL,
  shear_rate_per_s  REAL,
  strain            REAL,
  solid_fraction    REAL,
  mu_eff            REAL,
  inertial_number   REAL,
  reduced_pressure  REAL,
  UNIQUE (run_id, seq)
);

-- Simulation jobs submitted to meniscusd.
CREATE TABLE jobs (
  job_id              INTEGER PRIMARY KEY,
  request_id          TEXT NOT NULL UNIQUE,  -- of the SubmitJob: a resend returns the same job
  client              TEXT NOT NULL,
  name                TEXT NOT NULL DEFAULT '',
  priority            INTEGER NOT NULL DEFAULT 0,  -- higher first, then job_id order
  status              TEXT NOT NULL DEFAULT 'queued'
                        CHECK (status IN ('queued', 'running', 'done', 'failed', 'cancelled')),
  status_message      TEXT NOT NULL DEFAULT '',
  scene_json          TEXT NOT NULL,
  particles           INTEGER NOT NULL DEFAULT 0,
  target_strain       REAL NOT NULL DEFAULT 0,
  strain_done         REAL NOT NULL DEFAULT 0,
  progress_fraction   REAL NOT NULL DEFAULT 0,
  attempts            INTEGER NOT NULL DEFAULT 0,  -- worker starts, resumes included
  submitted_unix_ms   INTEGER NOT NULL,
  started_unix_ms     INTEGER,
  finished_unix_ms    INTEGER,
  checkpoint          BLOB,     -- the engine's complete state, to resume from
  checkpoint_strain   REAL,
  checkpoint_unix_ms  INTEGER
);
CREATE INDEX jobs_by_status_priority ON jobs (status, priority DESC, job_id);
CREATE INDEX jobs_by_client_status ON jobs (client, status);

CREATE TABLE job_tags (
  job_id  INTEGER NOT NULL REFERENCES jobs (job_id) ON DELETE CASCADE,
  tag     TEXT NOT NULL,
  PRIMARY KEY (job_id, tag)
);
CREATE INDEX job_tags_by_tag ON job_tags (tag);

-- The summary of a finished simulation: the main numbers as columns, everything in summary_json
-- (the summary.json of `meniscus run`).
CREATE TABLE simulation_results (
  job_id                INTEGER PRIMARY KEY REFERENCES jobs (job_id) ON DELETE CASCADE,
  status                TEXT NOT NULL,
  mu_eff                REAL,
  mu_eff_err            REAL,
  solid_fraction        REAL,
  solid_fraction_err    REAL,
  coordination          REAL,
  inertial_number       REAL,
  reduced_pressure      REAL,  -- NULL when dry
  normal_stress_pa      REAL,
  shear_rate_per_s      REAL,
  particles             INTEGER,
  steps                 INTEGER,
  strain                REAL,
  steady_from_strain    REAL,
  wall_s                REAL,
  seed                  INTEGER,
  engine_version        TEXT,
  summary_json          TEXT NOT NULL,
  stored_unix_ms        INTEGER NOT NULL
);

-- The time series of a simulation: one row per sample (timeseries.csv).
CREATE TABLE simulation_samples (
  job_id              INTEGER NOT NULL REFERENCES jobs (job_id) ON DELETE CASCADE,
  seq                 INTEGER NOT NULL,
  strain              REAL NOT NULL,
  time_s              REAL NOT NULL,
  mu_eff              REAL,
  solid_fraction      REAL,
  coordination        REAL,
  normal_stress_pa    REAL,
  shear_stress_pa     REAL,
  cell_height_m       REAL,
  kinetic_energy_j    REAL,
  max_overlap_over_d  REAL,
  UNIQUE (job_id, seq)
);

-- Steady states with error bars, of an experiment run or of a simulation job.
CREATE TABLE steady_states (
  steady_state_id          INTEGER PRIMARY KEY,
  source                   TEXT NOT NULL CHECK (source IN ('experiment', 'simulation')),
  run_id                   INTEGER REFERENCES experiment_runs (run_id) ON DELETE CASCADE,
  job_id                   INTEGER REFERENCES jobs (job_id) ON DELETE CASCADE,
  from_strain              REAL,
  to_strain                REAL,
  from_time_s              REAL,
  to_time_s                REAL,
  samples                  INTEGER,
  mu_eff                   REAL,
  mu_eff_err               REAL,
  mu_eff_std               REAL,
  solid_fraction           REAL,
  solid_fraction_err       REAL,
  solid_fraction_std       REAL,
  inertial_number          REAL,
  inertial_number_err      REAL,
  reduced_pressure         REAL,
  normal_stress_pa         REAL,
  normal_stress_std_pa     REAL,
  shear_rate_per_s         REAL,
  torque_std_nm            REAL,
  gap_std_m                REAL,
  detected_unix_ms         INTEGER NOT NULL,
  CHECK ((source = 'experiment' AND run_id IS NOT NULL AND job_id IS NULL)
      OR (source = 'simulation' AND job_id IS NOT NULL AND run_id IS NULL))
);

-- An experimental steady state against a simulated one.
CREATE TABLE comparisons (
  comparison_id                INTEGER PRIMARY KEY,
  run_id                       INTEGER NOT NULL REFERENCES experiment_runs (run_id) ON DELETE CASCADE,
  experiment_steady_state_id   INTEGER NOT NULL REFERENCES steady_states (steady_state_id),
  job_id                       INTEGER REFERENCES jobs (job_id),
  simulation_steady_state_id   INTEGER REFERENCES steady_states (steady_state_id),
  mu_eff_difference            REAL,  -- simulation minus experiment
  mu_eff_difference_err        REAL,
  solid_fraction_difference    REAL,
  solid_fraction_difference_err REAL,
  agrees                       INTEGER,  -- 1 when the differences are within the error bars
  notes                        TEXT NOT NULL DEFAULT '',
  compared_unix_ms             INTEGER NOT NULL
);
CREATE INDEX comparisons_by_run ON comparisons (run_id);
)sql";

// Migration 2 (the twin): what a comparison needs beyond migration 1's columns: the experiment's
// block, the simulation's values, where they came from, the z-scores, and the whole comparison
// as protobuf JSON of meniscus.v1.Comparison (what compare/<run_id> published).
constexpr std::string_view kMigration2 = R"sql(
ALTER TABLE comparisons ADD COLUMN block TEXT NOT NULL DEFAULT '';
ALTER TABLE comparisons ADD COLUMN inertial_number REAL;
ALTER TABLE comparisons ADD COLUMN reduced_pressure REAL;
ALTER TABLE comparisons ADD COLUMN simulation_source TEXT NOT NULL DEFAULT 'measured'
  CHECK (simulation_source IN ('measured', 'interpolated'));
ALTER TABLE comparisons ADD COLUMN simulation_mu_eff REAL;
ALTER TABLE comparisons ADD COLUMN simulation_mu_eff_err REAL;
ALTER TABLE comparisons ADD COLUMN simulation_solid_fraction REAL;
ALTER TABLE comparisons ADD COLUMN simulation_solid_fraction_err REAL;
ALTER TABLE comparisons ADD COLUMN z_mu_eff REAL;
ALTER TABLE comparisons ADD COLUMN z_solid_fraction REAL;
ALTER TABLE comparisons ADD COLUMN comparison_json TEXT NOT NULL DEFAULT '';
CREATE INDEX comparisons_by_experiment_steady_state ON comparisons (experiment_steady_state_id);
)sql";

// Migration 3 (acquisition): runs remember the request that opened them (a resent OpenRun finds
// its run), who ran them and the highest sequence stored without a gap (what is acknowledged);
// the export's blocks keep their labels and units; raw samples keep the file's own values; an
// experiment's steady states are per block, the whole record as protobuf JSON beside the columns.
constexpr std::string_view kMigration3 = R"sql(
ALTER TABLE experiment_runs ADD COLUMN request_id TEXT;
ALTER TABLE experiment_runs ADD COLUMN client TEXT NOT NULL DEFAULT '';
ALTER TABLE experiment_runs ADD COLUMN operator_name TEXT NOT NULL DEFAULT '';
ALTER TABLE experiment_runs ADD COLUMN source_encoding TEXT NOT NULL DEFAULT '';
ALTER TABLE experiment_runs ADD COLUMN cell_json TEXT NOT NULL DEFAULT '';
ALTER TABLE experiment_runs ADD COLUMN status_message TEXT NOT NULL DEFAULT '';
ALTER TABLE experiment_runs ADD COLUMN acked_seq INTEGER NOT NULL DEFAULT 0;  -- 1..acked_seq stored
ALTER TABLE experiment_runs ADD COLUMN stored_samples INTEGER NOT NULL DEFAULT 0;
CREATE UNIQUE INDEX experiment_runs_by_request ON experiment_runs (request_id);

-- The blocks (intervals, steps) of a run's export, with their columns as written.
CREATE TABLE run_blocks (
  run_id        INTEGER NOT NULL REFERENCES experiment_runs (run_id) ON DELETE CASCADE,
  block_index   INTEGER NOT NULL,  -- 0-based, in file order
  name          TEXT NOT NULL,
  source_line   INTEGER,
  block_json    TEXT NOT NULL,     -- meniscus.v1.RunBlock: labels, unit strings, channels
  analysed      INTEGER NOT NULL DEFAULT 0,  -- its steady state was looked for
  steady_note   TEXT NOT NULL DEFAULT '',    -- why it has none
  PRIMARY KEY (run_id, block_index)
);

ALTER TABLE raw_samples ADD COLUMN block_index INTEGER NOT NULL DEFAULT 0;
ALTER TABLE raw_samples ADD COLUMN marked_invalid INTEGER NOT NULL DEFAULT 0;
-- The point's values in the file's units, tab-separated, in the order of the block's columns.
ALTER TABLE raw_samples ADD COLUMN original_values TEXT NOT NULL DEFAULT '';
ALTER TABLE derived_samples ADD COLUMN block_index INTEGER NOT NULL DEFAULT 0;

ALTER TABLE steady_states ADD COLUMN block_index INTEGER;
ALTER TABLE steady_states ADD COLUMN block_name TEXT NOT NULL DEFAULT '';
ALTER TABLE steady_states ADD COLUMN shear_stress_pa REAL;
ALTER TABLE steady_states ADD COLUMN shear_stress_std_pa REAL;
ALTER TABLE steady_states ADD COLUMN gap_m REAL;
ALTER TABLE steady_states ADD COLUMN reduced_pressure_err REAL;
ALTER TABLE steady_states ADD COLUMN steady_json TEXT NOT NULL DEFAULT '';  -- meniscus.v1.SteadyState
CREATE UNIQUE INDEX steady_states_by_run_block ON steady_states (run_id, block_index);
)sql";

// Migration 4 (accuracy): the cost and error models pushed to the daemon (an accuracy study's
// fit, as protobuf JSON of meniscus.v1.CostAndErrorModel; the newest resolves accuracy-targeted
// scenes) and, per job, the model that resolved its target when it was submitted.
constexpr std::string_view kMigration4 = R"sql(
CREATE TABLE accuracy_models (
  model_id         INTEGER PRIMARY KEY,
  request_id       TEXT UNIQUE,              -- of the PutAccuracyModel: a resend stores nothing
  name             TEXT NOT NULL DEFAULT '',
  origin           TEXT NOT NULL DEFAULT '', -- a study folder or a file
  fitted_on        TEXT NOT NULL DEFAULT '', -- the scenes the study measured, one per line
  client           TEXT NOT NULL DEFAULT '',
  model_json       TEXT NOT NULL,
  created_unix_ms  INTEGER NOT NULL
);

-- NULL with a non-empty accuracy_model: the shipped default resolved it.
ALTER TABLE jobs ADD COLUMN accuracy_model_id INTEGER REFERENCES accuracy_models (model_id);
ALTER TABLE jobs ADD COLUMN accuracy_model TEXT NOT NULL DEFAULT '';  -- as Job.accuracy_model
)sql";

// Migration 5 (campaigns): a grid of states submitted as one, each cell following a job (its own,
// another cell's with the same resolved scene, or one that ran before). Jobs remember the reuse
// key of the scene they run (core/campaign's scene_key), so that a state is computed once.
constexpr std::string_view kMigration5 = R"sql(
ALTER TABLE jobs ADD COLUMN scene_key TEXT;  -- NULL: submitted before keys were kept
CREATE INDEX jobs_by_scene_key ON jobs (scene_key, status);

CREATE TABLE campaigns (
  campaign_id        INTEGER PRIMARY KEY,
  request_id         TEXT NOT NULL UNIQUE,  -- of the SubmitCampaign: a resend creates nothing
  name               TEXT NOT NULL DEFAULT '',
  client             TEXT NOT NULL,
  campaign_json      TEXT NOT NULL DEFAULT '',  -- the file as given, for provenance
  calibration        TEXT NOT NULL DEFAULT '',  -- which cost calibration priced its cells
  submitted_unix_ms  INTEGER NOT NULL
);

CREATE TABLE campaign_cells (
  campaign_id      INTEGER NOT NULL REFERENCES campaigns (campaign_id) ON DELETE CASCADE,
  cell_index       INTEGER NOT NULL,  -- grid order
  grid_json        TEXT NOT NULL,     -- the cell's axis values (a google.protobuf.Struct)
  scene_key        TEXT NOT NULL,
  predicted_cpu_s  REAL NOT NULL,
  job_id           INTEGER NOT NULL REFERENCES jobs (job_id),
  -- how the cell got its job: 'created' by this campaign, 'shared' with an earlier cell of the
  -- same scene, 'reused' from a job that existed before the campaign
  job_origin       TEXT NOT NULL CHECK (job_origin IN ('created', 'shared', 'reused')),
  PRIMARY KEY (campaign_id, cell_index)
);
CREATE INDEX campaign_cells_by_job ON campaign_cells (job_id);
)sql";

// Migration 6 (cost calibration): the CPU cost coefficients measured on each machine that runs
// jobs (meniscus.v1.CostCalibration as protobuf JSON; the machine is a host name, or
// "slurm:<partition>"), refined by the CPU time of the jobs it finishes; and, per job, the
// calibration its accuracy target was priced with at submission, so that a resume plans the
// configuration that was checked and checkpointed even after the calibration moved.
constexpr std::string_view kMigration6 = R"sql(
CREATE TABLE cost_calibrations (
  machine           TEXT PRIMARY KEY,
  calibration_json  TEXT NOT NULL,
  updated_unix_ms   INTEGER NOT NULL
);

-- Empty: priced with the shipped coefficients (or submitted before calibrations were kept).
ALTER TABLE jobs ADD COLUMN cost_calibration_json TEXT NOT NULL DEFAULT '';
)sql";

// Migration 7 (access): the client keys an admin allowed onto a CURVE daemon, each with the
// name that becomes its requests' client (and the owner of its jobs, runs and campaigns) and its
// role. A revoked key keeps its row, so that the list shows who had access until when.
constexpr std::string_view kMigration7 = R"sql(
CREATE TABLE client_keys (
  name             TEXT PRIMARY KEY,
  public_key       TEXT NOT NULL UNIQUE,  -- Z85, 40 characters
  role             TEXT NOT NULL CHECK (role IN ('reader', 'acquisition', 'submitter', 'admin')),
  allowed_by       TEXT NOT NULL,         -- the admin key's name, or 'local' (written with --db)
  allowed_unix_ms  INTEGER NOT NULL,
  revoked_unix_ms  INTEGER               -- NULL while allowed
);
)sql";

// Migration 8 (morphology): the liquid morphology measured on segmented tomography volumes, one
// row per volume; the classes (meniscus.v1.MorphologyClass list as protobuf JSON of a
// TomographyMorphology) beside the columns a query filters on.
constexpr std::string_view kMigration8 = R"sql(
CREATE TABLE tomographies (
  tomography_id            INTEGER PRIMARY KEY,
  file                     TEXT NOT NULL,
  name                     TEXT NOT NULL,
  material                 TEXT NOT NULL,
  liquid_content           REAL,            -- nominal, NULL when the volume did not say
  measured_liquid_content  REAL NOT NULL,
  strain                   REAL,            -- NULL when the volume did not say
  beads                    INTEGER NOT NULL,
  voxel_size_m             REAL NOT NULL,
  morphology_json          TEXT NOT NULL,   -- meniscus.v1.TomographyMorphology
  client                   TEXT NOT NULL,
  stored_unix_ms           INTEGER NOT NULL
);
CREATE INDEX tomographies_by_liquid_content ON tomographies (liquid_content, strain);
)sql";

// Append new migrations here; never edit one that has shipped.
constexpr std::array<std::string_view, 8> kMigrations = {kMigration1, kMigration2, kMigration3,
                                                         kMigration4, kMigration5, kMigration6,
                                                         kMigration7, kMigration8};

void set_schema_version(Database& db, int version) {
  // PRAGMA arguments cannot be bound parameters; the value is our own integer, not input.
  db.execute_script("PRAGMA user_version = " + std::to_string(version));
}

}  // namespace

int latest_schema_version() {
  return static_cast<int>(kMigrations.size());
}

int schema_version(Database& db) {
  Statement statement = db.prepare("PRAGMA user_version");
  statement.step();
  return static_cast<int>(statement.column_int(0));
}

int migrate(Database& db) {
  return migrate_to(db, latest_schema_version());
}

int migrate_to(Database& db, int version) {
  if (version < 0 || version > latest_schema_version())
    throw StorageError(SQLITE_MISUSE, "no schema version " + std::to_string(version));
  const int before = schema_version(db);
  if (before > latest_schema_version()) {
    throw StorageError(SQLITE_ERROR, db.path() + ": schema version " + std::to_string(before) +
                                         " is newer than this build's " +
                                         std::to_string(latest_schema_version()) +
                                         "; use a newer meniscus");
  }
  for (int next = before + 1; next <= version; ++next) {
    Transaction transaction(db);
    db.execute_script(kMigrations[static_cast<std::size_t>(next - 1)]);
    set_schema_version(db, next);
    transaction.commit();
  }
  return before;
}

Database open_and_migrate(const std::string& path, const OpenOptions& options) {
  Database db = Database::open(path, options);
  migrate(db);
  return db;
}

}  // namespace meniscus::storage
