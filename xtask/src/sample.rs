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

fn parse(args: &[String]) -> Result<Option<Options>, String> {
    if args.iter().any(|a| a == "--list") {
        if args.len() != 1 {
            return Err("--list takes no other argument".into());
        }
        return Ok(None);
    }
    let mut it = args.iter();
    let sampler = match it.next() {
        Some(s) if !s.starts_with("--") => s.clone(),
        _ => return Err("usage: cargo xtask sample <SAMPLER> [--PARAM VALUE]... | --list".into()),
    };
    let mut o = Options {
        sampler,
        params: Params::new(),
        precision: "f64".into(),
        n: None,
        seed: 0,
        from_stdin: false,
        pdf: false,
    };
    while let Some(a) = it.next() {
        let Some(name) = a.strip_prefix("--") else {
            return Err(format!("unexpected argument `{a}`"));
        };
        match name {
            "u-from-stdin" => o.from_stdin = true,
            "pdf" => o.pdf = true,
            _ => {
                let value = it.next().ok_or_else(|| format!("--{name} needs a value"))?;
                match name {
                    "precision" => o.precision = value.clone(),
                    "n" => {
                        o.n = Some(
                            value
                                .parse()
                                .map_err(|_| format!("--n: `{value}` is not a count"))?,
                        );
                    }
                    "seed" => {
                        o.seed = value
                            .parse()
                            .map_err(|_| format!("--seed: `{value}` is not a u64"))?
                    }
                    _ => {
                        if o.params.insert(name.to_string(), value.clone()).is_some() {
                            return Err(format!("--{name} given twice"));
                        }
                    }
                }
            }
        }
    }
    if o.from_stdin && o.n.is_some() {
        return Err("--n and --u-from-stdin exclude each other (stdin decides the count)".into());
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
                    return 0;
                }
            }
            return if out.flush().is_ok() { 0 } else { 1 };
        }
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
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
        Ok(()) => 0,
        Err(Failure::Input(e)) => {
            let _ = out.flush();
            eprintln!("error: {e}");
            2
        }
        Err(Failure::Io(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => 0,
        Err(Failure::Io(e)) => {
            eprintln!("error: {e}");
            1
        }
    }
}
