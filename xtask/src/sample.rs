//! `cargo xtask sample`: samples of any sampler for outside tools.
//!
//! ```text
//! cargo xtask sample <SAMPLER> [--PARAM VALUE]... [--precision f32|f64] [--n N] [--seed S] [--u-from-stdin] [--pdf]
//! cargo xtask sample --list
//! ```
//!
//! One sample per line, values separated by one space, floats in Rust's shortest round-trip
//! form (`{:?}`), so that parsing a value back gives the same bits.

use crate::catalogue::ENTRIES;
use crate::cli::{self, Arg, Command, Stop, choice, flag, option};
use crate::registry::{CliFloat, Params, build_seeded, list_line};
use mc_validate::erased::Point;
use std::io::{BufRead, Write};

/// Default number of samples.
pub const DEFAULT_N: usize = 10;

struct Options {
    sampler: String,
    params: Params,
    precision: String,
    n: Option<usize>,
    seed: u64,
    from_stdin: bool,
    pdf: bool,
}

/// The command line of `cargo xtask sample`.
pub const COMMAND: Command = Command {
    name: "sample",
    about: "Samples of any sampler of the catalogue for outside tools: one sample per line, \
values separated by one space, floats in shortest round-trip form. `sample <SAMPLER> --help` \
also lists that sampler's parameters.",
    args: &[Arg {
        name: "SAMPLER",
        required: false,
        choices: &[],
        help: "a sampler's name (`--list` shows every one with its parameters)",
    }],
    options: &[
        flag("list", "every sampler with its parameters, one per line"),
        choice(
            "precision",
            "P",
            &["f32", "f64"],
            "the float type (default f64)",
        ),
        option("n", "N", "the number of samples (default 10)"),
        option(
            "seed",
            "S",
            "the PCG32 seed of the uniforms, or of a randomized point set (default 0)",
        ),
        flag(
            "u-from-stdin",
            "map the uniforms given on stdin, one sample's per line",
        ),
        flag("pdf", "append the pdf of each sample"),
    ],
    free_options: Some("a parameter of the sampler (see `--list`)"),
};

fn parse(args: &[String]) -> Result<Option<Options>, Stop> {
    let p = match COMMAND.parse(args) {
        Err(Stop::Help(mut text)) => {
            // `sample <SAMPLER> --help`: that sampler's parameters too.
            if let Some(entry) = args
                .first()
                .and_then(|name| crate::catalogue::find(name).ok())
            {
                text.push_str(&format!(
                    "\nParameters of `{}`: {}\n",
                    entry.name,
                    list_line(entry)
                ));
            }
            return Err(Stop::Help(text));
        }
        other => other?,
    };
    if p.flag("list") {
        if args.len() != 1 {
            return Err(p.bad("--list takes no other argument"));
        }
        return Ok(None);
    }
    let Some(sampler) = p.args.first().cloned() else {
        return Err(p.bad("missing <SAMPLER> (or --list)"));
    };
    let entry = crate::catalogue::find(&sampler).map_err(Stop::Bad)?;
    for key in p.free.keys() {
        if !entry.params.iter().any(|q| q.name == key) {
            let known = entry
                .params
                .iter()
                .map(|q| q.name)
                .chain(COMMAND.options.iter().map(|o| o.name));
            let hint = cli::closest(key, known)
                .map(|c| format!(": did you mean `--{c}`?"))
                .unwrap_or_default();
            let takes: Vec<String> = entry
                .params
                .iter()
                .map(|q| format!("--{}", q.name))
                .collect();
            return Err(p.bad(format!(
                "sampler `{sampler}` takes no parameter --{key}{hint} (it takes: {})",
                if takes.is_empty() {
                    "none".to_string()
                } else {
                    takes.join(", ")
                }
            )));
        }
    }
    let o = Options {
        sampler,
        params: p.free.clone(),
        precision: p.value("precision").unwrap_or("f64").to_string(),
        n: p.parse("n", "a count", |_: &usize| true)?,
        seed: p.parse("seed", "a u64", |_: &u64| true)?.unwrap_or(0),
        from_stdin: p.flag("u-from-stdin"),
        pdf: p.flag("pdf"),
    };
    if o.from_stdin && o.n.is_some() {
        return Err(p.bad("--n and --u-from-stdin exclude each other (stdin decides the count)"));
    }
    Ok(Some(o))
}

/// One output line of a sample, with its pdf if asked.
pub fn format_line<F: CliFloat>(x: &Point<F>, pdf: Option<F>) -> String {
    let mut parts: Vec<String> = match x {
        Point::Scalar(v) => vec![format!("{v:?}")],
        Point::Index(i) => vec![i.to_string()],
        Point::Planar(a, b) => vec![format!("{a:?}"), format!("{b:?}")],
        Point::Direction(a, b, c) => vec![format!("{a:?}"), format!("{b:?}"), format!("{c:?}")],
        Point::Many(v) => v.iter().map(|c| format!("{c:?}")).collect(),
    };
    if let Some(p) = pdf {
        parts.push(format!("{p:?}"));
    }
    parts.join(" ")
}

/// The outcome of a run: `Err` is one line for stderr (exit code 2).
fn run<F: CliFloat>(
    o: &Options,
    out: &mut dyn Write,
    input: &mut dyn BufRead,
) -> Result<(), Failure> {
    let built = build_seeded::<F>(&o.sampler, &o.params, o.seed).map_err(Failure::Input)?;
    if let Some(points) = built.points {
        if o.from_stdin {
            return Err(Failure::Input(format!(
                "`{}` is a point set: it maps no uniforms (--u-from-stdin)",
                o.sampler
            )));
        }
        let s = built.sampler;
        for i in 0..o.n.unwrap_or(DEFAULT_N) as u64 {
            let x = Point::Many(points(i).map_err(Failure::Input)?);
            let pdf = o.pdf.then(|| s.pdf(x.clone()));
            writeln!(out, "{}", format_line(&x, pdf)).map_err(Failure::Io)?;
        }
        return out.flush().map_err(Failure::Io);
    }
    let s = built.sampler;
    let k = s.uniforms;
    let mut u = vec![F::ZERO; k];
    let emit = |u: &[F], out: &mut dyn Write| -> Result<(), Failure> {
        let x = s.sample(u);
        let pdf = o.pdf.then(|| s.pdf(x.clone()));
        writeln!(out, "{}", format_line(&x, pdf)).map_err(Failure::Io)
    };
    if o.from_stdin {
        let mut line = String::new();
        let mut number = 0usize;
        loop {
            line.clear();
            let read = input.read_line(&mut line).map_err(Failure::Io)?;
            if read == 0 {
                break;
            }
            number += 1;
            let fields: Vec<&str> = line.split_whitespace().collect();
            if fields.len() != k {
                return Err(Failure::Input(format!(
                    "stdin line {number}: {} values, but `{}` takes {k} uniform(s) per sample",
                    fields.len(),
                    o.sampler
                )));
            }
            for (slot, f) in u.iter_mut().zip(&fields) {
                let v: F = f.parse().map_err(|_| {
                    Failure::Input(format!(
                        "stdin line {number}: `{f}` is not an {} number",
                        F::NAME
                    ))
                })?;
                if !(v >= F::ZERO && v < F::ONE) {
                    return Err(Failure::Input(format!(
                        "stdin line {number}: `{f}` is not a canonical uniform in [0, 1)"
                    )));
                }
                *slot = v;
            }
            emit(&u, out)?;
        }
    } else {
        let mut rng = mc_rng::Pcg32::from_seed_and_index(o.seed, 0);
        for _ in 0..o.n.unwrap_or(DEFAULT_N) {
            for v in u.iter_mut() {
                *v = rng.uniform::<F>();
            }
            emit(&u, out)?;
        }
    }
    out.flush().map_err(Failure::Io)
}

enum Failure {
    Input(String),
    Io(std::io::Error),
}

/// Runs `sample` with its arguments; returns the process exit code.
pub fn main(args: &[String]) -> i32 {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let options = match parse(args) {
        Ok(Some(o)) => o,
        Ok(None) => {
            for e in ENTRIES {
                if writeln!(out, "{}", list_line(e)).is_err() {
                    return cli::SUCCESS;
                }
            }
            return if out.flush().is_ok() {
                cli::SUCCESS
            } else {
                cli::FAILED
            };
        }
        Err(stop) => return stop.report(),
    };
    let stdin = std::io::stdin();
    let mut input = stdin.lock();
    let result = match options.precision.as_str() {
        "f32" => run::<f32>(&options, &mut out, &mut input),
        "f64" => run::<f64>(&options, &mut out, &mut input),
        other => Err(Failure::Input(format!(
            "--precision: `{other}` is neither f32 nor f64"
        ))),
    };
    match result {
        Ok(()) => cli::SUCCESS,
        Err(Failure::Input(e)) => {
            let _ = out.flush();
            eprintln!("error: {e}");
            cli::BAD_INPUT
        }
        // A closed pipe (`| head`) is the reader's choice, not a failure.
        Err(Failure::Io(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => cli::SUCCESS,
        Err(Failure::Io(e)) => {
            eprintln!("error: {e}");
            cli::FAILED
        }
    }
}
