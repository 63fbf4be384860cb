//! `cargo xtask bench --peers`: the ratio table against the ecosystem peers.
//!
//! Runs every side-by-side criterion bench of the `montecarlo-benches` package
//! (`cargo bench -p montecarlo-benches --bench NAME -- ARGS`, with the workspace's
//! `[profile.bench]`, fat LTO and one codegen unit, on the baseline target: `RUSTFLAGS` is
//! cleared for the child, so no `target-cpu`), then reads criterion's
//! `<criterion dir>/<group>/<id>/new/estimates.json` for every pair of [`ROWS`] and writes
//! `target/bench/ratios.md`.
//!
//! The criterion directory is `target/bench/criterion` (given to criterion as `CRITERION_HOME`;
//! `--criterion-dir` changes it), not criterion's usual `target/criterion`, so that a
//! `cargo bench` run by someone else in the same target directory cannot replace an estimate
//! between our run and our reading. `--no-run --criterion-dir target/criterion` makes a table
//! from the usual place.
//!
//! The figure taken from each file is criterion's `median` point estimate: the median, over
//! criterion's samples, of the time of one iteration. Both sides of a pair do the same work per
//! iteration, so the ratio of medians is the ratio of times per sample. The median rather than
//! the mean, because the machine is shared and the mean follows the slow outliers.
//!
//! A pair whose estimate is absent, unreadable, from a bench that failed, or (when this command
//! ran the bench) older than the run is reported as missing, never as a number, and the command then exits with 1 after
//! writing the table.
//!
//! Options: `--quick` (criterion `--warm-up-time 1 --measurement-time 2`), `--only B1,B2`
//! (only those benches and their rows), `--no-run` (only read the estimates already on disk),
//! `--criterion-dir DIR`, `--out DIR`.
//!
//! (Over 600 lines: the pairs table, the criterion-output parser and the ratio report belong to
//! one command and are tested together; the pairs alone are a third of it.)

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Instant, SystemTime};

use crate::cli;

/// The command line of `cargo xtask bench --peers` (the words after `bench`, less `--peers`).
pub const COMMAND: cli::Command = cli::Command {
    name: "bench --peers",
    about: "Runs every criterion bench of montecarlo-benches side by side with its peers and \
writes target/bench/ratios.md: ours/peer in f32 and f64, the target and whether it is met. \
Exit code 1 if an estimate is missing.",
    args: &[],
    options: &[
        cli::flag("quick", "criterion's --warm-up-time 1 --measurement-time 2"),
        cli::option(
            "only",
            "BENCH[,BENCH...]",
            "only these benches and their rows (rng, exponential, distributions, sphere, tables, \
sobol, accumulator, parallel; run in that order)",
        ),
        cli::flag(
            "no-run",
            "build the table from the estimates already on disk",
        ),
        cli::option(
            "criterion-dir",
            "DIR",
            "where criterion's estimates are (default target/bench/criterion)",
        ),
        cli::option("out", "DIR", "where the table goes (default target/bench)"),
    ],
    free_options: None,
};

/// The criterion arguments of `--quick`.
const QUICK_ARGUMENTS: [&str; 5] = ["--warm-up-time", "1", "--measurement-time", "2", "--noplot"];

/// The criterion arguments of a full run (criterion's default times).
const FULL_ARGUMENTS: [&str; 1] = ["--noplot"];

/// A bench target of `montecarlo-benches`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Bench {
    /// `benches/rng.rs`.
    Rng,
    /// `benches/exponential.rs`.
    Exponential,
    /// `benches/distributions.rs`.
    Distributions,
    /// `benches/sphere.rs`.
    Sphere,
    /// `benches/tables.rs`.
    Tables,
    /// `benches/sobol.rs`.
    Sobol,
    /// `benches/accumulator.rs`.
    Accumulator,
    /// `benches/parallel.rs`.
    Parallel,
}

impl Bench {
    /// Every bench, in the order they are run.
    pub const ALL: [Bench; 8] = [
        Bench::Rng,
        Bench::Exponential,
        Bench::Distributions,
        Bench::Sphere,
        Bench::Tables,
        Bench::Sobol,
        Bench::Accumulator,
        Bench::Parallel,
    ];

    /// The `--bench` name.
    pub fn name(self) -> &'static str {
        match self {
            Bench::Rng => "rng",
            Bench::Exponential => "exponential",
            Bench::Distributions => "distributions",
            Bench::Sphere => "sphere",
            Bench::Tables => "tables",
            Bench::Sobol => "sobol",
            Bench::Accumulator => "accumulator",
            Bench::Parallel => "parallel",
        }
    }

    fn from_name(name: &str) -> Option<Bench> {
        Bench::ALL.into_iter().find(|b| b.name() == name)
    }
}

/// How a pair's figure is formed and compared with its target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// ours/peer, time over time: met when ≤ the target.
    LowerIsBetter,
    /// peer/ours, a speed-up (the "peer" is the baseline we improve on): met when ≥ the target.
    HigherIsBetter,
}

/// The criterion IDs of one precision of a row: our benchmark and the peer's, in one group.
#[derive(Clone, Copy, Debug)]
pub struct Pair {
    /// The criterion group.
    pub group: &'static str,
    /// Our benchmark's ID inside the group (`ours/16` for a parameterised ID).
    pub ours: &'static str,
    /// The peer's ID inside the group.
    pub peer: &'static str,
}

/// One row of the table: what is ours, what it is timed against, where the estimates are, the target.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    /// Our side, as the table shows it.
    pub ours: &'static str,
    /// The peer, as the table shows it.
    pub peer: &'static str,
    /// The bench target that produces both estimates.
    pub bench: Bench,
    /// The f32 pair, if the row has one.
    pub f32: Option<Pair>,
    /// The f64 pair, if the row has one.
    pub f64: Option<Pair>,
    /// The target ratio (or speed-up).
    pub target: f64,
    /// Which way the target goes.
    pub direction: Direction,
}

const fn pair(group: &'static str, ours: &'static str, peer: &'static str) -> Option<Pair> {
    Some(Pair { group, ours, peer })
}

/// Every pair of the table, with its target (issue 13; the per-coordinate Sobol rows carry the
/// README's ≤ 1.0).
pub const ROWS: &[Row] = &[
    Row {
        ours: "`Pcg32::uniform`",
        peer: "`rand_pcg::Pcg32` + `StandardUniform`",
        bench: Bench::Rng,
        f32: pair("pcg32_uniform", "ours_f32", "rand_pcg_f32"),
        f64: pair("pcg32_uniform", "ours_f64", "rand_pcg_f64"),
        target: 1.05,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`Exponential` scalar, RNG included",
        peer: "`rand_distr::Exp1` (ziggurat)",
        bench: Bench::Exponential,
        f32: pair(
            "exponential_scalar",
            "ours_rate1_f32",
            "rand_distr_exp1_f32",
        ),
        f64: pair(
            "exponential_scalar",
            "ours_rate1_f64",
            "rand_distr_exp1_f64",
        ),
        target: 0.8,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`Exponential` over a slice (`fill_uniform` + `sample_slice`)",
        peer: "`rand_distr::Exp1`, one draw per element",
        bench: Bench::Exponential,
        f32: pair(
            "exponential_batch",
            "ours_sample_slice_f32",
            "rand_distr_exp1_f32",
        ),
        f64: pair(
            "exponential_batch",
            "ours_sample_slice_f64",
            "rand_distr_exp1_f64",
        ),
        target: 0.5,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`StandardNormal` (inversion) scalar, RNG included",
        peer: "`rand_distr::StandardNormal` (ziggurat)",
        bench: Bench::Distributions,
        f32: pair(
            "normal_scalar",
            "ours_standard_f32",
            "rand_distr_standard_normal_f32",
        ),
        f64: pair(
            "normal_scalar",
            "ours_standard_f64",
            "rand_distr_standard_normal_f64",
        ),
        target: 1.0,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`UniformSphere`",
        peer: "`rand_distr::UnitSphere` (rejection)",
        bench: Bench::Sphere,
        f32: pair(
            "sphere",
            "ours_uniform_sphere_f32",
            "rand_distr_unit_sphere_f32",
        ),
        f64: pair(
            "sphere",
            "ours_uniform_sphere_f64",
            "rand_distr_unit_sphere_f64",
        ),
        target: 0.6,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`CosineHemisphere`",
        peer: "`rand_distr::UnitSphere` (rejection)",
        bench: Bench::Sphere,
        f32: pair(
            "sphere",
            "ours_cosine_hemisphere_f32",
            "rand_distr_unit_sphere_f32",
        ),
        f64: pair(
            "sphere",
            "ours_cosine_hemisphere_f64",
            "rand_distr_unit_sphere_f64",
        ),
        target: 0.6,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`AliasTable` build, N = 16",
        peer: "`rand_distr::weighted::WeightedAliasIndex`",
        bench: Bench::Tables,
        f32: pair("alias_build_f32", "ours/16", "rand_distr/16"),
        f64: pair("alias_build_f64", "ours/16", "rand_distr/16"),
        target: 0.5,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`AliasTable` build, N = 1024",
        peer: "`rand_distr::weighted::WeightedAliasIndex`",
        bench: Bench::Tables,
        f32: pair("alias_build_f32", "ours/1024", "rand_distr/1024"),
        f64: pair("alias_build_f64", "ours/1024", "rand_distr/1024"),
        target: 0.5,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`AliasTable` build, N = 10⁶",
        peer: "`rand_distr::weighted::WeightedAliasIndex`",
        bench: Bench::Tables,
        f32: pair("alias_build_f32", "ours/1000000", "rand_distr/1000000"),
        f64: pair("alias_build_f64", "ours/1000000", "rand_distr/1000000"),
        target: 0.5,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`AliasTable` sample, N = 16",
        peer: "`rand_distr::weighted::WeightedAliasIndex`",
        bench: Bench::Tables,
        f32: pair("alias_sample_f32", "ours/16", "rand_distr/16"),
        f64: pair("alias_sample_f64", "ours/16", "rand_distr/16"),
        target: 0.8,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`AliasTable` sample, N = 1024",
        peer: "`rand_distr::weighted::WeightedAliasIndex`",
        bench: Bench::Tables,
        f32: pair("alias_sample_f32", "ours/1024", "rand_distr/1024"),
        f64: pair("alias_sample_f64", "ours/1024", "rand_distr/1024"),
        target: 0.8,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`AliasTable` sample, N = 10⁶",
        peer: "`rand_distr::weighted::WeightedAliasIndex`",
        bench: Bench::Tables,
        f32: pair("alias_sample_f32", "ours/1000000", "rand_distr/1000000"),
        f64: pair("alias_sample_f64", "ours/1000000", "rand_distr/1000000"),
        target: 0.8,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`PiecewiseConstant1D` index, N = 10⁶ (guide table)",
        peer: "`rand::distr::weighted::WeightedIndex`",
        bench: Bench::Tables,
        f32: pair(
            "piecewise_constant_sample_f32",
            "ours_index/1000000",
            "rand_weighted_index/1000000",
        ),
        f64: pair(
            "piecewise_constant_sample_f64",
            "ours_index/1000000",
            "rand_weighted_index/1000000",
        ),
        target: 0.5,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`OwenSobol::sample_4d`",
        peer: "`sobol_burley::sample_4d` (f32 only)",
        bench: Bench::Sobol,
        f32: pair(
            "sobol_4d",
            "ours_owen_sobol_4d_f32",
            "sobol_burley_sample_4d_f32",
        ),
        f64: pair(
            "sobol_4d",
            "ours_owen_sobol_4d_f64",
            "sobol_burley_sample_4d_f32",
        ),
        target: 0.8,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`OwenSobol` per coordinate",
        peer: "`sobol_burley::sample` (f32 only)",
        bench: Bench::Sobol,
        f32: pair(
            "sobol_per_coordinate",
            "ours_owen_sobol_f32",
            "sobol_burley_sample_f32",
        ),
        f64: pair(
            "sobol_per_coordinate",
            "ours_owen_sobol_f64",
            "sobol_burley_sample_f32",
        ),
        target: 1.0,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`Sobol` (Joe–Kuo, Owen) per coordinate",
        peer: "`sobol_burley::sample` (f32 only)",
        bench: Bench::Sobol,
        f32: pair(
            "sobol_per_coordinate",
            "ours_joe_kuo_owen_f32",
            "sobol_burley_sample_f32",
        ),
        f64: pair(
            "sobol_per_coordinate",
            "ours_joe_kuo_owen_f64",
            "sobol_burley_sample_f32",
        ),
        target: 1.0,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`Accumulator::push`",
        peer: "a plain f64 sum",
        bench: Bench::Accumulator,
        f32: pair("accumulator", "ours_push_f32", "plain_sum_f32"),
        f64: pair("accumulator", "ours_push_f64", "plain_sum_f64"),
        target: 2.0,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "`Accumulator::extend_from_slice`",
        peer: "a plain f64 sum",
        bench: Bench::Accumulator,
        f32: pair("accumulator", "ours_extend_from_slice_f32", "plain_sum_f32"),
        f64: pair("accumulator", "ours_extend_from_slice_f64", "plain_sum_f64"),
        target: 2.0,
        direction: Direction::LowerIsBetter,
    },
    Row {
        ours: "parallel scaling: `estimate_parallel`, all threads",
        peer: "`estimate_chunked`, the same chunks on one thread",
        bench: Bench::Parallel,
        f32: None,
        f64: pair("parallel", "parallel_all_threads", "chunked_one_thread"),
        target: 1.8,
        direction: Direction::HigherIsBetter,
    },
];

/// A statistic of criterion's `estimates.json`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Statistic {
    /// The median over criterion's samples of the time per iteration.
    Median,
    /// The mean of the same (the tests read it to tell the two apart).
    #[cfg_attr(not(test), expect(dead_code, reason = "the table uses the median"))]
    Mean,
}

impl Statistic {
    fn key(self) -> &'static str {
        match self {
            Statistic::Median => "median",
            Statistic::Mean => "mean",
        }
    }
}

/// The statistic the table is made of.
pub const STATISTIC: Statistic = Statistic::Median;

/// A JSON value, as far as `estimates.json` needs one.
#[derive(Clone, Debug, PartialEq)]
enum Json {
    Null,
    Bool(bool),
    Number(f64),
    Text(String),
    List(Vec<Json>),
    Object(Vec<(String, Json)>),
}

struct JsonParser<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl JsonParser<'_> {
    fn skip_space(&mut self) {
        while self.bytes.get(self.at).is_some_and(u8::is_ascii_whitespace) {
            self.at += 1;
        }
    }

    fn error(&self, what: &str) -> String {
        format!("{what} at byte {}", self.at)
    }

    fn expect(&mut self, byte: u8) -> Result<(), String> {
        self.skip_space();
        if self.bytes.get(self.at) == Some(&byte) {
            self.at += 1;
            Ok(())
        } else {
            Err(self.error(&format!("expected `{}`", byte as char)))
        }
    }

    fn literal(&mut self, word: &str, value: Json) -> Result<Json, String> {
        if self.bytes[self.at..].starts_with(word.as_bytes()) {
            self.at += word.len();
            Ok(value)
        } else {
            Err(self.error("unknown literal"))
        }
    }

    fn value(&mut self) -> Result<Json, String> {
        self.skip_space();
        match self.bytes.get(self.at) {
            None => Err(self.error("unexpected end")),
            Some(b'{') => self.object(),
            Some(b'[') => self.list(),
            Some(b'"') => self.text().map(Json::Text),
            Some(b't') => self.literal("true", Json::Bool(true)),
            Some(b'f') => self.literal("false", Json::Bool(false)),
            Some(b'n') => self.literal("null", Json::Null),
            Some(_) => self.number(),
        }
    }

    fn number(&mut self) -> Result<Json, String> {
        let start = self.at;
        while self
            .bytes
            .get(self.at)
            .is_some_and(|b| b.is_ascii_digit() || matches!(b, b'-' | b'+' | b'.' | b'e' | b'E'))
        {
            self.at += 1;
        }
        let text = std::str::from_utf8(&self.bytes[start..self.at]).unwrap_or("");
        text.parse::<f64>()
            .map(Json::Number)
            .map_err(|_| format!("`{text}` is not a number at byte {start}"))
    }

    fn text(&mut self) -> Result<String, String> {
        self.expect(b'"')?;
        let mut out = Vec::new();
        loop {
            match self.bytes.get(self.at) {
                None => return Err(self.error("unterminated string")),
                Some(b'"') => {
                    self.at += 1;
                    return String::from_utf8(out).map_err(|_| self.error("invalid UTF-8"));
                }
                Some(b'\\') => {
                    // Escapes are kept as written: no key or value we read contains one.
                    out.push(b'\\');
                    if let Some(&next) = self.bytes.get(self.at + 1) {
                        out.push(next);
                    }
                    self.at += 2;
                }
                Some(&b) => {
                    out.push(b);
                    self.at += 1;
                }
            }
        }
    }

    fn list(&mut self) -> Result<Json, String> {
        self.expect(b'[')?;
        let mut items = Vec::new();
        self.skip_space();
        if self.bytes.get(self.at) == Some(&b']') {
            self.at += 1;
            return Ok(Json::List(items));
        }
        loop {
            items.push(self.value()?);
            self.skip_space();
            match self.bytes.get(self.at) {
                Some(b',') => self.at += 1,
                Some(b']') => {
                    self.at += 1;
                    return Ok(Json::List(items));
                }
                _ => return Err(self.error("expected `,` or `]`")),
            }
        }
    }

    fn object(&mut self) -> Result<Json, String> {
        self.expect(b'{')?;
        let mut members = Vec::new();
        self.skip_space();
        if self.bytes.get(self.at) == Some(&b'}') {
            self.at += 1;
            return Ok(Json::Object(members));
        }
        loop {
            self.skip_space();
            let key = self.text()?;
            self.expect(b':')?;
            members.push((key, self.value()?));
            self.skip_space();
            match self.bytes.get(self.at) {
                Some(b',') => self.at += 1,
                Some(b'}') => {
                    self.at += 1;
                    return Ok(Json::Object(members));
                }
                _ => return Err(self.error("expected `,` or `}`")),
            }
        }
    }
}

fn parse_json(text: &str) -> Result<Json, String> {
    let mut parser = JsonParser {
        bytes: text.as_bytes(),
        at: 0,
    };
    let value = parser.value()?;
    parser.skip_space();
    if parser.at == parser.bytes.len() {
        Ok(value)
    } else {
        Err(parser.error("trailing characters"))
    }
}

fn member<'a>(value: &'a Json, key: &str) -> Option<&'a Json> {
    match value {
        Json::Object(members) => members.iter().find(|(k, _)| k == key).map(|(_, v)| v),
        _ => None,
    }
}

/// The `point_estimate` of `statistic` in the text of a criterion `estimates.json`: a time per
/// iteration in nanoseconds, finite and positive.
///
/// # Errors
/// A message if the text is not JSON, lacks the statistic or its point estimate, or the value is
/// not a finite positive number.
pub fn point_estimate(json: &str, statistic: Statistic) -> Result<f64, String> {
    let root = parse_json(json)?;
    let estimate = member(&root, statistic.key())
        .ok_or_else(|| format!("no `{}` estimate", statistic.key()))?;
    match member(estimate, "point_estimate") {
        Some(&Json::Number(x)) if x.is_finite() && x > 0.0 => Ok(x),
        Some(Json::Number(x)) => Err(format!(
            "`{}.point_estimate` is {x}, not a positive time",
            statistic.key()
        )),
        Some(_) => Err(format!(
            "`{}.point_estimate` is not a number",
            statistic.key()
        )),
        None => Err(format!("no `{}.point_estimate`", statistic.key())),
    }
}

/// What was read for one criterion ID.
#[derive(Clone, Debug, PartialEq)]
pub enum Estimate {
    /// The time per iteration, nanoseconds.
    Nanoseconds(f64),
    /// No usable estimate, and why.
    Missing(String),
}

/// Where criterion writes the estimates of `group`/`id`.
pub fn estimate_path(criterion_dir: &Path, group: &str, id: &str) -> PathBuf {
    let mut path = criterion_dir.join(criterion_safe(group));
    for part in id.split('/') {
        path.push(criterion_safe(part));
    }
    path.join("new").join("estimates.json")
}

/// Criterion's directory names replace these characters with `_`.
fn criterion_safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if matches!(
                c,
                '?' | '"' | '/' | '\\' | '*' | '<' | '>' | ':' | '|' | '^'
            ) {
                '_'
            } else {
                c
            }
        })
        .collect()
}

/// Reads one estimate; with `not_before`, a file last written before it is stale.
fn read_estimate(path: &Path, not_before: Option<SystemTime>) -> Estimate {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) => return Estimate::Missing(format!("{}: {e}", path.display())),
    };
    if let Some(start) = not_before {
        match std::fs::metadata(path).and_then(|m| m.modified()) {
            Ok(modified) if modified >= start => {}
            Ok(_) => {
                return Estimate::Missing(format!(
                    "{}: stale (written before this run; the bench did not produce it)",
                    path.display()
                ));
            }
            Err(e) => return Estimate::Missing(format!("{}: {e}", path.display())),
        }
    }
    match point_estimate(&text, STATISTIC) {
        Ok(x) => Estimate::Nanoseconds(x),
        Err(e) => Estimate::Missing(format!("{}: {e}", path.display())),
    }
}

/// One precision's cell of a row.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// The row has no pair in this precision.
    NotApplicable,
    /// The figure (ratio or speed-up).
    Value(f64),
    /// At least one of the two estimates is missing.
    Missing,
}

impl Cell {
    /// The cell of `pair` from the estimates read.
    fn of(
        pair: Option<Pair>,
        direction: Direction,
        estimates: &BTreeMap<(String, String), Estimate>,
    ) -> Cell {
        let Some(pair) = pair else {
            return Cell::NotApplicable;
        };
        let get = |id: &str| estimates.get(&(pair.group.to_string(), id.to_string()));
        match (get(pair.ours), get(pair.peer)) {
            (Some(Estimate::Nanoseconds(ours)), Some(Estimate::Nanoseconds(peer))) => {
                Cell::Value(match direction {
                    Direction::LowerIsBetter => ours / peer,
                    Direction::HigherIsBetter => peer / ours,
                })
            }
            _ => Cell::Missing,
        }
    }

    fn text(&self) -> String {
        match self {
            Cell::NotApplicable => "—".into(),
            Cell::Value(x) => format!("{x:.2}"),
            Cell::Missing => "**missing**".into(),
        }
    }
}

/// Whether `value` meets the target.
fn meets(value: f64, target: f64, direction: Direction) -> bool {
    match direction {
        Direction::LowerIsBetter => value <= target,
        Direction::HigherIsBetter => value >= target,
    }
}

/// The "met" column: `yes` when every applicable cell meets the target, else what is not.
fn verdict(row: &Row, cells: [&Cell; 2]) -> String {
    let mut missed = Vec::new();
    let mut missing = Vec::new();
    for (name, cell) in ["f32", "f64"].into_iter().zip(cells) {
        match cell {
            Cell::NotApplicable => {}
            Cell::Value(x) if meets(*x, row.target, row.direction) => {}
            Cell::Value(_) => missed.push(name),
            Cell::Missing => missing.push(name),
        }
    }
    let mut parts = Vec::new();
    if !missed.is_empty() {
        parts.push(format!("no ({})", missed.join(", ")));
    }
    if !missing.is_empty() {
        parts.push(format!("missing ({})", missing.join(", ")));
    }
    if parts.is_empty() {
        "yes".into()
    } else {
        parts.join("; ")
    }
}

fn target_text(row: &Row) -> String {
    // `2.0`, not `2`; `1.05` as written.
    let target = if row.target.fract() == 0.0 {
        format!("{:.1}", row.target)
    } else {
        format!("{}", row.target)
    };
    match row.direction {
        Direction::LowerIsBetter => format!("≤ {target}"),
        Direction::HigherIsBetter => format!("≥ {target} (speed-up, higher is better)"),
    }
}

/// What the header of the table states.
pub struct Header {
    /// The date and time of the run, UTC.
    pub date: String,
    /// CPU model and core count.
    pub machine: String,
    /// The command as typed.
    pub command: String,
    /// What the command ran (or that it ran nothing).
    pub ran: String,
}

/// The markdown of the table: header, one row per pair, the missing estimates, the raw figures.
pub fn render(
    header: &Header,
    rows: &[Row],
    estimates: &BTreeMap<(String, String), Estimate>,
) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# Ratios against the ecosystem peers\n");
    let _ = writeln!(md, "- Date: {}", header.date);
    let _ = writeln!(md, "- Machine: {}", header.machine);
    let _ = writeln!(md, "- Command: `{}`", header.command);
    let _ = writeln!(md, "- {}", header.ran);
    let _ = writeln!(
        md,
        "- Figures: criterion's `{}` point estimate of the time per iteration (`new/estimates.json`); \
         a ratio is ours/peer of the same work (lower is better) unless the target says speed-up, \
         which is baseline/ours.\n",
        STATISTIC.key()
    );
    let _ = writeln!(md, "| ours | peer | f32 | f64 | target | met |");
    let _ = writeln!(md, "|---|---|---|---|---|---|");
    let mut missing_rows = 0;
    for row in rows {
        let f32 = Cell::of(row.f32, row.direction, estimates);
        let f64 = Cell::of(row.f64, row.direction, estimates);
        missing_rows += usize::from(f32 == Cell::Missing || f64 == Cell::Missing);
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            row.ours,
            row.peer,
            f32.text(),
            f64.text(),
            target_text(row),
            verdict(row, [&f32, &f64])
        );
    }
    let missing: Vec<(&(String, String), &String)> = estimates
        .iter()
        .filter_map(|(k, e)| match e {
            Estimate::Missing(why) => Some((k, why)),
            Estimate::Nanoseconds(_) => None,
        })
        .collect();
    if !missing.is_empty() {
        let _ = writeln!(
            md,
            "\n**{missing_rows} row(s) incomplete: {} estimate(s) missing.**\n",
            missing.len()
        );
        for ((group, id), why) in missing {
            let _ = writeln!(md, "- `{group}/{id}`: {why}");
        }
    }
    let _ = writeln!(md, "\n## Estimates read (ns per iteration)\n");
    let _ = writeln!(md, "| group | id | {} |", STATISTIC.key());
    let _ = writeln!(md, "|---|---|---|");
    for ((group, id), e) in estimates {
        let value = match e {
            Estimate::Nanoseconds(x) => format!("{x:.1}"),
            Estimate::Missing(_) => "missing".into(),
        };
        let _ = writeln!(md, "| {group} | {id} | {value} |");
    }
    md
}

/// `YYYY-MM-DD HH:MM UTC` of a count of seconds since 1970-01-01 00:00 UTC.
pub fn utc_date_time(seconds: u64) -> String {
    let is_leap = |y: u64| (y.is_multiple_of(4) && !y.is_multiple_of(100)) || y.is_multiple_of(400);
    let mut days = seconds / 86_400;
    let of_day = seconds % 86_400;
    let mut year = 1970;
    loop {
        let length = if is_leap(year) { 366 } else { 365 };
        if days < length {
            break;
        }
        days -= length;
        year += 1;
    }
    let february = if is_leap(year) { 29 } else { 28 };
    let mut month = 1;
    for length in [31, february, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31] {
        if days < length {
            break;
        }
        days -= length;
        month += 1;
    }
    format!(
        "{year:04}-{month:02}-{:02} {:02}:{:02} UTC",
        days + 1,
        of_day / 3600,
        of_day % 3600 / 60
    )
}

/// The CPU model (the first `model name` of `/proc/cpuinfo`) and the logical CPU count.
fn machine() -> String {
    let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let model = info
        .lines()
        .find(|l| l.starts_with("model name") || l.starts_with("Model"))
        .and_then(|l| l.split_once(':'))
        .map_or("unknown CPU model".to_string(), |(_, v)| {
            v.trim().to_string()
        });
    let processors = info.lines().filter(|l| l.starts_with("processor")).count();
    let available = std::thread::available_parallelism().map_or(0, |n| n.get());
    format!(
        "{model}; {processors} logical CPUs in /proc/cpuinfo, {available} available to this process; {} {}",
        std::env::consts::OS,
        std::env::consts::ARCH
    )
}

/// The options of `--peers`.
pub struct Options {
    quick: bool,
    only: Vec<Bench>,
    run: bool,
    criterion_dir: PathBuf,
    out: PathBuf,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// The cargo target directory: `$CARGO_TARGET_DIR`, else the workspace's `target`.
fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(|| workspace_root().join("target"), PathBuf::from)
}

/// The options of `--peers` from its parsed command line.
pub fn options(p: &cli::Parsed) -> Result<Options, cli::Stop> {
    let mut only = Vec::new();
    for name in p.value("only").unwrap_or_default().split(',') {
        if name.is_empty() {
            continue;
        }
        let names = Bench::ALL.map(Bench::name);
        let bench = Bench::from_name(name).ok_or_else(|| {
            p.bad(format!(
                "--only: no bench `{name}` (one of {}){}",
                names.join(", "),
                cli::suggestion(name, names)
            ))
        })?;
        if !only.contains(&bench) {
            only.push(bench);
        }
    }
    Ok(Options {
        quick: p.flag("quick"),
        only,
        run: !p.flag("no-run"),
        criterion_dir: p.value("criterion-dir").map_or_else(
            || target_dir().join("bench").join("criterion"),
            PathBuf::from,
        ),
        out: p
            .value("out")
            .map_or_else(|| target_dir().join("bench"), PathBuf::from),
    })
}

/// The words of a command line as the ratio table quotes them: as given, with `--name=value`
/// split into `--name value`.
fn quoted(args: &[String]) -> Vec<String> {
    args.iter()
        .flat_map(
            |a| match a.strip_prefix("--").and_then(|b| b.split_once('=')) {
                Some((name, value)) => vec![format!("--{name}"), value.to_string()],
                None => vec![a.clone()],
            },
        )
        .collect()
}

/// Runs `--peers` with `options`, parsed from `args` (the words after `bench`, less `--peers`,
/// which the table quotes); see the module docs. The exit code: 0, or 1 if an estimate is
/// missing or a bench failed (after writing the table).
pub fn run(options: &Options, args: &[String]) -> i32 {
    let started = SystemTime::now();
    let clock = Instant::now();
    let benches: Vec<Bench> = if options.only.is_empty() {
        Bench::ALL.to_vec()
    } else {
        Bench::ALL
            .into_iter()
            .filter(|b| options.only.contains(b))
            .collect()
    };
    let criterion_args: &[&str] = if options.quick {
        &QUICK_ARGUMENTS
    } else {
        &FULL_ARGUMENTS
    };
    let bench_command = format!(
        "cargo bench -p montecarlo-benches --bench NAME -- {}",
        criterion_args.join(" ")
    );

    // Run the benches; remember when each started so that older files count as stale, and
    // which failed so that none of their files count.
    let mut ran_at: BTreeMap<Bench, SystemTime> = BTreeMap::new();
    let mut timings = Vec::new();
    let mut failures = Vec::new();
    let mut failed: BTreeMap<Bench, String> = BTreeMap::new();
    if options.run {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        for &bench in &benches {
            eprintln!("peers: {}", bench_command.replace("NAME", bench.name()));
            ran_at.insert(bench, SystemTime::now());
            let bench_clock = Instant::now();
            let status = Command::new(&cargo)
                .current_dir(workspace_root())
                .args([
                    "bench",
                    "-p",
                    "montecarlo-benches",
                    "--bench",
                    bench.name(),
                    "--",
                ])
                .args(criterion_args)
                .env_remove("RUSTFLAGS")
                .env_remove("CARGO_ENCODED_RUSTFLAGS")
                .env("CRITERION_HOME", &options.criterion_dir)
                .status();
            timings.push(format!(
                "{} {:.0} s",
                bench.name(),
                bench_clock.elapsed().as_secs_f64()
            ));
            let failure = match status {
                Ok(s) if s.success() => continue,
                Ok(s) => format!("`{}` exited with {s}", bench.name()),
                Err(e) => format!("`{}` did not start: {e}", bench.name()),
            };
            failed.insert(bench, failure.clone());
            failures.push(failure);
        }
    }

    let rows: Vec<Row> = ROWS
        .iter()
        .filter(|r| benches.contains(&r.bench))
        .copied()
        .collect();
    let mut estimates = BTreeMap::new();
    for row in &rows {
        for pair in [row.f32, row.f64].into_iter().flatten() {
            for id in [pair.ours, pair.peer] {
                let key = (pair.group.to_string(), id.to_string());
                estimates.entry(key).or_insert_with(|| {
                    if let Some(failure) = failed.get(&row.bench) {
                        return Estimate::Missing(format!(
                            "{failure}: no file is taken from a failed bench"
                        ));
                    }
                    let path = estimate_path(&options.criterion_dir, pair.group, id);
                    read_estimate(&path, ran_at.get(&row.bench).copied())
                });
            }
        }
    }

    let mut command = String::from("cargo xtask bench --peers");
    for a in quoted(args) {
        command.push(' ');
        command.push_str(&a);
    }
    let bench_names: Vec<&str> = benches.iter().map(|b| b.name()).collect();
    let ran = if options.run {
        format!(
            "Ran `{bench_command}` with RUSTFLAGS cleared ([profile.bench]: fat LTO, one codegen unit; baseline target, no target-cpu) for NAME in {}, in {:.0} s ({}){}; estimates from `{}`.",
            bench_names.join(", "),
            clock.elapsed().as_secs_f64(),
            timings.join(", "),
            if failures.is_empty() {
                String::new()
            } else {
                format!("; **failed: {}**", failures.join("; "))
            },
            options.criterion_dir.display()
        )
    } else {
        format!(
            "Ran no bench (`--no-run`): estimates already under `{}`, of whatever run wrote them.",
            options.criterion_dir.display()
        )
    };
    let seconds = started
        .duration_since(SystemTime::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let header = Header {
        date: utc_date_time(seconds),
        machine: machine(),
        command,
        ran,
    };
    let markdown = render(&header, &rows, &estimates);
    if let Err(e) = std::fs::create_dir_all(&options.out) {
        eprintln!("error: {}: {e}", options.out.display());
        return 1;
    }
    let path = options.out.join("ratios.md");
    if let Err(e) = std::fs::write(&path, &markdown) {
        eprintln!("error: {}: {e}", path.display());
        return 1;
    }
    print!("{markdown}");
    println!("ratios: {}", path.display());
    let missing = estimates
        .values()
        .filter(|e| matches!(e, Estimate::Missing(_)))
        .count();
    if missing > 0 || !failures.is_empty() {
        eprintln!(
            "error: {missing} estimate(s) missing{}",
            if failures.is_empty() {
                String::new()
            } else {
                format!(", {}", failures.join("; "))
            }
        );
        1
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shape criterion 0.8 writes (values invented).
    const FIXTURE: &str = r#"{"mean":{"confidence_interval":{"confidence_level":0.95,"lower_bound":5365.6,"upper_bound":5382.1},"point_estimate":5373.25,"standard_error":4.2},"median":{"confidence_interval":{"confidence_level":0.95,"lower_bound":5359.0,"upper_bound":5370.3},"point_estimate":5363.5,"standard_error":2.5},"median_abs_dev":{"confidence_interval":{"confidence_level":0.95,"lower_bound":15.6,"upper_bound":26.8},"point_estimate":20.125,"standard_error":2.6},"slope":null,"std_dev":{"confidence_interval":{"confidence_level":0.95,"lower_bound":27.5,"upper_bound":56.2},"point_estimate":42.3,"standard_error":7.4}}"#;

    fn fixture_with_median(value: &str) -> String {
        FIXTURE.replace(
            "\"point_estimate\":5363.5",
            &format!("\"point_estimate\":{value}"),
        )
    }

    #[test]
    fn the_median_and_the_mean_are_read_not_the_median_absolute_deviation() {
        assert_eq!(point_estimate(FIXTURE, Statistic::Median), Ok(5363.5));
        assert_eq!(point_estimate(FIXTURE, Statistic::Mean), Ok(5373.25));
        let spaced =
            "{ \"median\" : { \"point_estimate\" : 1.5e3 } ,\n \"mean\": {\"point_estimate\": 2} }";
        assert_eq!(point_estimate(spaced, Statistic::Median), Ok(1500.0));
    }

    #[test]
    fn bad_estimates_are_errors_not_numbers() {
        for (json, what) in [
            ("", "empty"),
            ("{\"mean\":{\"point_estimate\":1.0}}", "no median"),
            ("{\"median\":{\"standard_error\":1.0}}", "no point estimate"),
            ("{\"median\":{\"point_estimate\":\"fast\"}}", "a string"),
            ("{\"median\":{\"point_estimate\":null}}", "null"),
            (&fixture_with_median("0"), "zero"),
            (&fixture_with_median("-3.5"), "negative"),
            (&fixture_with_median("1e999"), "infinite"),
            (&FIXTURE[..200], "truncated"),
            (&format!("{FIXTURE}x"), "trailing"),
        ] {
            assert!(
                point_estimate(json, Statistic::Median).is_err(),
                "{what}: {json}"
            );
        }
    }

    #[test]
    fn estimate_paths_follow_criterion_layout() {
        let dir = Path::new("/c");
        assert_eq!(
            estimate_path(dir, "alias_build_f32", "ours/1024"),
            Path::new("/c/alias_build_f32/ours/1024/new/estimates.json")
        );
        assert_eq!(
            estimate_path(dir, "g", "a:b"),
            Path::new("/c/g/a_b/new/estimates.json")
        );
    }

    #[test]
    fn every_row_has_a_pair_and_a_positive_target() {
        for row in ROWS {
            assert!(row.f32.is_some() || row.f64.is_some(), "{}", row.ours);
            assert!(row.target > 0.0, "{}", row.ours);
        }
    }

    fn estimates(values: &[(&str, &str, Option<f64>)]) -> BTreeMap<(String, String), Estimate> {
        values
            .iter()
            .map(|&(g, id, v)| {
                (
                    (g.to_string(), id.to_string()),
                    v.map_or(Estimate::Missing(format!("{g}/{id}: no such file")), |x| {
                        Estimate::Nanoseconds(x)
                    }),
                )
            })
            .collect()
    }

    fn header() -> Header {
        Header {
            date: "2026-01-02 03:04 UTC".into(),
            machine: "Test CPU; 2 logical CPUs".into(),
            command: "cargo xtask bench --peers --quick".into(),
            ran: "Ran nothing.".into(),
        }
    }

    fn line_of<'a>(md: &'a str, start: &str) -> &'a str {
        md.lines()
            .find(|l| l.starts_with(start))
            .unwrap_or_else(|| panic!("no line starting `{start}` in\n{md}"))
    }

    #[test]
    fn rows_show_ratios_targets_and_verdicts() {
        let lower = Row {
            ours: "ours A",
            peer: "peer A",
            bench: Bench::Rng,
            f32: pair("g", "ours_f32", "peer_f32"),
            f64: pair("g", "ours_f64", "peer_f64"),
            target: 0.8,
            direction: Direction::LowerIsBetter,
        };
        let speed_up = Row {
            ours: "ours B",
            peer: "peer B",
            bench: Bench::Parallel,
            f32: None,
            f64: pair("p", "parallel", "one_thread"),
            target: 1.8,
            direction: Direction::HigherIsBetter,
        };
        let e = estimates(&[
            ("g", "ours_f32", Some(300.0)),
            ("g", "peer_f32", Some(400.0)),
            ("g", "ours_f64", Some(900.0)),
            ("g", "peer_f64", Some(1000.0)),
            ("p", "parallel", Some(100.0)),
            ("p", "one_thread", Some(190.0)),
        ]);
        let md = render(&header(), &[lower, speed_up], &e);
        for needle in [
            "- Date: 2026-01-02 03:04 UTC",
            "- Machine: Test CPU; 2 logical CPUs",
            "- Command: `cargo xtask bench --peers --quick`",
            "`median` point estimate",
            "| ours | peer | f32 | f64 | target | met |",
        ] {
            assert!(md.contains(needle), "no `{needle}` in\n{md}");
        }
        assert_eq!(
            line_of(&md, "| ours A"),
            "| ours A | peer A | 0.75 | 0.90 | ≤ 0.8 | no (f64) |"
        );
        assert_eq!(
            line_of(&md, "| ours B"),
            "| ours B | peer B | — | 1.90 | ≥ 1.8 (speed-up, higher is better) | yes |"
        );
        assert_eq!(line_of(&md, "| g | ours_f32"), "| g | ours_f32 | 300.0 |");
        assert!(!md.contains("missing"), "{md}");
    }

    #[test]
    fn a_missing_estimate_is_shown_as_missing_never_as_a_number() {
        let row = Row {
            ours: "ours A",
            peer: "peer A",
            bench: Bench::Rng,
            f32: pair("g", "ours_f32", "peer_f32"),
            f64: pair("g", "ours_f64", "peer_f64"),
            target: 1.05,
            direction: Direction::LowerIsBetter,
        };
        let e = estimates(&[
            ("g", "ours_f32", Some(500.0)),
            ("g", "peer_f32", Some(500.0)),
            ("g", "ours_f64", Some(700.0)),
            ("g", "peer_f64", None),
        ]);
        let md = render(&header(), &[row], &e);
        assert_eq!(
            line_of(&md, "| ours A"),
            "| ours A | peer A | 1.00 | **missing** | ≤ 1.05 | missing (f64) |"
        );
        assert!(md.contains("**1 row(s) incomplete: 1 estimate(s) missing.**"));
        assert!(md.contains("- `g/peer_f64`: g/peer_f64: no such file"));
        assert_eq!(line_of(&md, "| g | peer_f64"), "| g | peer_f64 | missing |");
    }

    #[test]
    fn whole_targets_keep_one_decimal() {
        let texts: Vec<String> = ROWS.iter().map(target_text).collect();
        for needle in [
            "≤ 2.0",
            "≤ 1.05",
            "≤ 0.8",
            "≥ 1.8 (speed-up, higher is better)",
        ] {
            assert!(
                texts.iter().any(|t| t == needle),
                "no `{needle}` in {texts:?}"
            );
        }
    }

    #[test]
    fn dates_are_civil_utc() {
        assert_eq!(utc_date_time(0), "1970-01-01 00:00 UTC");
        assert_eq!(utc_date_time(951_782_400), "2000-02-29 00:00 UTC");
        assert_eq!(utc_date_time(951_868_800 - 60), "2000-02-29 23:59 UTC");
        assert_eq!(utc_date_time(1_767_225_600), "2026-01-01 00:00 UTC");
        assert_eq!(utc_date_time(4_107_542_400), "2100-03-01 00:00 UTC");
    }

    fn words(line: &str) -> Vec<String> {
        line.split_whitespace().map(String::from).collect()
    }

    /// The options of `bench --peers LINE`, through [`COMMAND`].
    fn parsed(line: &str) -> Result<Options, cli::Stop> {
        options(&COMMAND.parse(&words(line))?)
    }

    fn bad(line: &str) -> String {
        match parsed(line) {
            Err(cli::Stop::Bad(message)) => message,
            Err(stop) => panic!("`{line}`: {stop:?}"),
            Ok(_) => panic!("`{line}` should be bad input"),
        }
    }

    #[test]
    fn every_option_parses_to_its_value_through_the_spec() {
        let o = parsed("").unwrap();
        assert!(!o.quick && o.run && o.only.is_empty());
        assert_eq!(
            o.criterion_dir,
            target_dir().join("bench").join("criterion")
        );
        assert_eq!(o.out, target_dir().join("bench"));
        let o = parsed("--quick --only sobol,rng,sobol --no-run --criterion-dir /c/d --out=/o/p")
            .unwrap();
        assert!(o.quick && !o.run);
        assert_eq!(o.only, [Bench::Sobol, Bench::Rng], "as given, once each");
        assert_eq!(o.criterion_dir, Path::new("/c/d"));
        assert_eq!(o.out, Path::new("/o/p"));
        // Empty names are skipped: `--only ,` is every bench.
        assert!(parsed("--only ,").unwrap().only.is_empty());
        let every = Bench::ALL.map(Bench::name).join(",");
        assert_eq!(parsed(&format!("--only {every}")).unwrap().only, Bench::ALL);
    }

    #[test]
    fn options_reject_unknown_benches_with_the_list_of_names() {
        assert_eq!(
            bad("--only rng,nope"),
            "--only: no bench `nope` (one of rng, exponential, distributions, sphere, tables, \
sobol, accumulator, parallel) (see `cargo xtask bench --peers --help`)"
        );
        assert!(bad("--only sobl").contains("did you mean `sobol`?"));
        assert!(bad("--only").contains("--only needs a value"));
        assert!(bad("--bogus").starts_with("unknown option `--bogus`"));
        assert!(bad("--no-run=yes").contains("takes no value"));
        let Err(cli::Stop::Help(help)) = parsed("--no-run --help") else {
            panic!("--help is help")
        };
        for b in Bench::ALL {
            assert!(help.contains(b.name()), "--help names `{}`", b.name());
        }
    }

    #[test]
    fn the_table_quotes_the_words_as_given_with_values_split() {
        assert_eq!(
            quoted(&words("--only=rng,alias --quick --out=a=b")),
            words("--only rng,alias --quick --out a=b")
        );
        assert_eq!(
            quoted(&words("--no-run --only rng")),
            words("--no-run --only rng")
        );
    }
}
