//! The one command-line parser of every subcommand: flags, `--name value` (or `--name=value`)
//! options, positional arguments, `--help` per subcommand listing its options and arguments,
//! "did you mean" for unknown subcommands, options and choices, and one exit-code convention:
//! [`SUCCESS`] (0), [`FAILED`] (1: a check failed, or the task could not finish), [`BAD_INPUT`]
//! (2: an unknown name, a missing or invalid value). Each subcommand states its [`Command`];
//! what a value means is the subcommand's to check, through [`Parsed`]'s typed getters.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::str::FromStr;

/// The exit code of a run whose checks all passed.
pub const SUCCESS: i32 = 0;
/// The exit code of a run with a failed check (or a task that could not finish).
pub const FAILED: i32 = 1;
/// The exit code of bad input: an unknown subcommand, option or name, a missing or invalid value.
pub const BAD_INPUT: i32 = 2;

/// An option of a subcommand.
#[derive(Clone, Copy, Debug)]
pub struct Opt {
    /// Its name, without the dashes.
    pub name: &'static str,
    /// The placeholder of its value (`"N"`, `"DIR"`), or `None` for a flag.
    pub value: Option<&'static str>,
    /// The values it accepts, where they are a fixed list (checked by the parser).
    pub choices: &'static [&'static str],
    /// One line of help.
    pub help: &'static str,
}

/// A flag: `--name`.
pub const fn flag(name: &'static str, help: &'static str) -> Opt {
    Opt {
        name,
        value: None,
        choices: &[],
        help,
    }
}

/// An option with a value: `--name VALUE`.
pub const fn option(name: &'static str, value: &'static str, help: &'static str) -> Opt {
    Opt {
        name,
        value: Some(value),
        choices: &[],
        help,
    }
}

/// An option whose value is one of `choices`.
pub const fn choice(
    name: &'static str,
    value: &'static str,
    choices: &'static [&'static str],
    help: &'static str,
) -> Opt {
    Opt {
        name,
        value: Some(value),
        choices,
        help,
    }
}

/// A positional argument of a subcommand.
#[derive(Clone, Copy, Debug)]
pub struct Arg {
    /// Its placeholder (`SAMPLER`).
    pub name: &'static str,
    /// Whether it must be given.
    pub required: bool,
    /// The values it accepts, where they are a fixed list (checked by the parser).
    pub choices: &'static [&'static str],
    /// One line of help.
    pub help: &'static str,
}

/// A subcommand's command line.
#[derive(Clone, Copy, Debug)]
pub struct Command {
    /// The words after `cargo xtask` (`"stress"`, `"bench --peers"`).
    pub name: &'static str,
    /// What it does, in one or two sentences.
    pub about: &'static str,
    /// Its positional arguments, in order.
    pub args: &'static [Arg],
    /// Its options.
    pub options: &'static [Opt],
    /// Whether it also takes options it does not list (`sample`'s `--PARAM VALUE`, checked by
    /// the subcommand), described by this line.
    pub free_options: Option<&'static str>,
}

/// Why a command line was not run: `--help` was asked for, or the input is bad.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Stop {
    /// The help text to print on stdout (exit [`SUCCESS`]).
    Help(String),
    /// One line for stderr, without the `error: ` prefix (exit [`BAD_INPUT`]).
    Bad(String),
}

impl Stop {
    /// Prints the help on stdout or the error on stderr (one line), and gives the exit code.
    pub fn report(&self) -> i32 {
        match self {
            Stop::Help(text) => print!("{text}"),
            Stop::Bad(message) => eprintln!("error: {message}"),
        }
        self.exit_code()
    }

    /// The exit code.
    pub fn exit_code(&self) -> i32 {
        match self {
            Stop::Help(_) => SUCCESS,
            Stop::Bad(_) => BAD_INPUT,
        }
    }
}

/// The candidate `name` most likely meant: the only one it begins (at least two characters
/// of), else the nearest within an edit distance of 3 (and less than the name is long).
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let candidates: Vec<&str> = candidates.into_iter().collect();
    let prefixed: Vec<&str> = candidates
        .iter()
        .copied()
        .filter(|c| name.chars().count() >= 2 && c.starts_with(name))
        .collect();
    if let [only] = prefixed.as_slice() {
        return Some(only);
    }
    candidates
        .into_iter()
        .map(|c| (crate::registry::edit_distance(c, name), c))
        // At most 3 edits, and at most a third of the name: `--bogus` suggests nothing.
        .filter(|&(d, _)| d <= 3 && d <= name.chars().count().div_ceil(3))
        .min()
        .map(|(_, c)| c)
}

/// `: did you mean `X`?` or nothing.
pub fn suggestion<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    closest(name, candidates)
        .map(|c| format!(": did you mean `{c}`?"))
        .unwrap_or_default()
}

/// `text` with its words wrapped onto lines of at most `width` characters.
fn wrap(text: &str, width: usize) -> String {
    let mut out = String::new();
    let mut line = 0;
    for word in text.split_whitespace() {
        let n = word.chars().count();
        if line > 0 && line + 1 + n > width {
            out.push('\n');
            line = 0;
        } else if line > 0 {
            out.push(' ');
            line += 1;
        }
        out.push_str(word);
        line += n;
    }
    out
}

/// A parsed command line.
#[derive(Clone, Debug, Default)]
pub struct Parsed {
    /// The positional arguments, in order.
    pub args: Vec<String>,
    /// The listed options given, by name (flags with an empty value).
    options: BTreeMap<String, String>,
    /// The unlisted `--name value` options of a command with [`Command::free_options`].
    pub free: BTreeMap<String, String>,
    command: &'static str,
}

impl Command {
    /// The `--help` text: usage, what it does, arguments and options.
    pub fn help(&self) -> String {
        let mut usage = format!("usage: cargo xtask {}", self.name);
        for a in self.args {
            if a.required {
                let _ = write!(usage, " <{}>", a.name);
            } else {
                let _ = write!(usage, " [{}]", a.name);
            }
        }
        if !self.options.is_empty() {
            usage.push_str(" [OPTIONS]");
        }
        if self.free_options.is_some() {
            usage.push_str(" [--PARAM VALUE]...");
        }
        let mut text = format!("{usage}\n\n{}\n", wrap(self.about, 96));
        let line = |text: &mut String, left: String, help: &str| {
            let _ = writeln!(text, "  {left:<28} {help}");
        };
        if !self.args.is_empty() {
            text.push_str("\nArguments:\n");
            for a in self.args {
                let mut help = a.help.to_string();
                if !a.choices.is_empty() {
                    let _ = write!(help, " (one of: {})", a.choices.join(", "));
                }
                line(&mut text, format!("<{}>", a.name), &help);
            }
        }
        text.push_str("\nOptions:\n");
        for o in self.options {
            let left = match o.value {
                Some(v) => format!("--{} {v}", o.name),
                None => format!("--{}", o.name),
            };
            let mut help = o.help.to_string();
            if !o.choices.is_empty() {
                let _ = write!(help, " (one of: {})", o.choices.join(", "));
            }
            line(&mut text, left, &help);
        }
        if let Some(free) = self.free_options {
            line(&mut text, "--PARAM VALUE".into(), free);
        }
        line(&mut text, "-h, --help".into(), "print this help");
        text
    }

    fn find(&self, name: &str) -> Option<&Opt> {
        self.options.iter().find(|o| o.name == name)
    }

    fn bad(&self, message: String) -> Stop {
        Stop::Bad(format!(
            "{message} (see `cargo xtask {} --help`)",
            self.name
        ))
    }

    /// Parses `args` (the words after the subcommand's name).
    pub fn parse(&self, args: &[String]) -> Result<Parsed, Stop> {
        if args.iter().any(|a| a == "--help" || a == "-h") {
            return Err(Stop::Help(self.help()));
        }
        let mut parsed = Parsed {
            command: self.name,
            ..Parsed::default()
        };
        let mut it = args.iter();
        while let Some(word) = it.next() {
            let Some(body) = word.strip_prefix("--") else {
                if word.starts_with('-') && word.len() > 1 && word.parse::<f64>().is_err() {
                    return Err(self.bad(format!("unknown option `{word}`")));
                }
                parsed.args.push(word.clone());
                continue;
            };
            let (name, inline) = match body.split_once('=') {
                Some((n, v)) => (n, Some(v.to_string())),
                None => (body, None),
            };
            let listed = self.find(name);
            let takes_value = match listed {
                Some(o) => o.value.is_some(),
                None if self.free_options.is_some() => true,
                None => {
                    let names = self.options.iter().map(|o| o.name);
                    let hint = closest(name, names)
                        .map(|c| format!(": did you mean `--{c}`?"))
                        .unwrap_or_default();
                    return Err(self.bad(format!("unknown option `--{name}`{hint}")));
                }
            };
            let value = if takes_value {
                match inline {
                    Some(v) => v,
                    None => it
                        .next()
                        .cloned()
                        .ok_or_else(|| self.bad(format!("--{name} needs a value")))?,
                }
            } else if inline.is_some() {
                return Err(self.bad(format!("--{name} takes no value")));
            } else {
                String::new()
            };
            if let Some(o) = listed
                && !o.choices.is_empty()
                && !o.choices.contains(&value.as_str())
            {
                return Err(self.bad(format!(
                    "--{name}: `{value}` is not one of {}{}",
                    o.choices.join(", "),
                    suggestion(&value, o.choices.iter().copied())
                )));
            }
            let slot = if listed.is_some() {
                &mut parsed.options
            } else {
                &mut parsed.free
            };
            if slot.insert(name.to_string(), value).is_some() {
                return Err(self.bad(format!("--{name} given twice")));
            }
        }
        if parsed.args.len() > self.args.len() {
            return Err(self.bad(format!(
                "unexpected argument `{}`",
                parsed.args[self.args.len()]
            )));
        }
        for (i, a) in self.args.iter().enumerate() {
            match parsed.args.get(i) {
                None if a.required => {
                    return Err(self.bad(format!("missing <{}>", a.name)));
                }
                Some(v) if !a.choices.is_empty() && !a.choices.contains(&v.as_str()) => {
                    return Err(self.bad(format!(
                        "<{}>: `{v}` is not one of {}{}",
                        a.name,
                        a.choices.join(", "),
                        suggestion(v, a.choices.iter().copied())
                    )));
                }
                _ => {}
            }
        }
        Ok(parsed)
    }
}

impl Parsed {
    /// Whether flag (or option) `name` was given.
    pub fn flag(&self, name: &str) -> bool {
        self.options.contains_key(name)
    }

    /// The value of option `name`, if given.
    pub fn value(&self, name: &str) -> Option<&str> {
        self.options.get(name).map(String::as_str)
    }

    /// The value of option `name` parsed as `T` and accepted by `valid`, described by `what`
    /// ("a u64", "a count ≥ 100") in the error.
    pub fn parse<T: FromStr>(
        &self,
        name: &str,
        what: &str,
        valid: impl Fn(&T) -> bool,
    ) -> Result<Option<T>, Stop> {
        let Some(raw) = self.value(name) else {
            return Ok(None);
        };
        match raw.parse::<T>() {
            Ok(v) if valid(&v) => Ok(Some(v)),
            _ => Err(Stop::Bad(format!(
                "--{name}: `{raw}` is not {what} (see `cargo xtask {} --help`)",
                self.command
            ))),
        }
    }

    /// An error about this command line, pointing to its help.
    pub fn bad(&self, message: impl std::fmt::Display) -> Stop {
        Stop::Bad(format!(
            "{message} (see `cargo xtask {} --help`)",
            self.command
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEMO: Command = Command {
        name: "demo",
        about: "A demonstration.",
        args: &[Arg {
            name: "WHAT",
            required: false,
            choices: &["first", "second"],
            help: "what to do",
        }],
        options: &[
            flag("quick", "be quick"),
            option("seed", "S", "the seed"),
            choice("only", "PART", &["sweep", "warps"], "one part"),
        ],
        free_options: None,
    };

    fn words(line: &str) -> Vec<String> {
        line.split_whitespace().map(String::from).collect()
    }

    fn bad(line: &str) -> String {
        match DEMO.parse(&words(line)) {
            Err(Stop::Bad(message)) => message,
            other => panic!("`{line}` should be bad input: {other:?}"),
        }
    }

    #[test]
    fn flags_values_and_arguments_are_parsed() {
        let p = DEMO
            .parse(&words("second --quick --seed 7 --only=warps"))
            .unwrap();
        assert!(p.flag("quick"));
        assert_eq!(p.value("seed"), Some("7"));
        assert_eq!(p.value("only"), Some("warps"));
        assert_eq!(p.args, ["second"]);
        assert_eq!(p.parse::<u64>("seed", "a u64", |_| true), Ok(Some(7)));
        let none = DEMO.parse(&[]).unwrap();
        assert!(!none.flag("quick"));
        assert_eq!(none.parse::<u64>("seed", "a u64", |_| true), Ok(None));
        // A negative number is a value, not an option.
        assert!(DEMO.parse(&words("--seed -3")).is_ok());
    }

    #[test]
    fn unknown_names_get_a_suggestion() {
        let m = bad("--quik");
        assert!(
            m.starts_with("unknown option `--quik`: did you mean `--quick`?"),
            "{m}"
        );
        assert!(m.contains("cargo xtask demo --help"), "{m}");
        assert_eq!(
            bad("--zzzzzzzz"),
            "unknown option `--zzzzzzzz` (see `cargo xtask demo --help`)"
        );
        assert!(bad("--only sweeep").contains("did you mean `sweep`?"));
        assert!(bad("frist").contains("did you mean `first`?"));
        assert!(bad("sec").contains("did you mean `second`?"), "a prefix");
        assert!(
            !bad("--s 1").contains("did you mean"),
            "`s` begins two names"
        );
        assert!(bad("-q").contains("unknown option `-q`"));
        // Three edits from `out`, but more than a third of the name: no suggestion.
        assert_eq!(super::closest("bogus", ["out", "quick"]), None);
        assert_eq!(super::closest("seeds", ["seed"]), Some("seed"));
    }

    #[test]
    fn bad_values_and_shapes_are_errors() {
        assert!(bad("--seed").contains("--seed needs a value"));
        assert!(bad("--quick=yes").contains("takes no value"));
        assert!(bad("--seed 1 --seed 2").contains("given twice"));
        assert!(bad("first second").contains("unexpected argument `second`"));
        let p = DEMO.parse(&words("--seed x")).unwrap();
        let e = p.parse::<u64>("seed", "a u64", |_| true).unwrap_err();
        assert_eq!(
            e,
            Stop::Bad("--seed: `x` is not a u64 (see `cargo xtask demo --help`)".into())
        );
        let p = DEMO.parse(&words("--seed 5")).unwrap();
        assert!(p.parse::<u64>("seed", "a seed ≥ 10", |&s| s >= 10).is_err());
    }

    #[test]
    fn help_lists_every_option_and_argument() {
        for line in ["--help", "--quick -h", "--bogus --help"] {
            let Err(Stop::Help(text)) = DEMO.parse(&words(line)) else {
                panic!("`{line}` asks for help");
            };
            assert_eq!(text, DEMO.help());
        }
        let text = DEMO.help();
        assert!(
            text.starts_with("usage: cargo xtask demo [WHAT] [OPTIONS]\n"),
            "{text}"
        );
        for needle in [
            "<WHAT>",
            "first, second",
            "--quick",
            "--seed S",
            "--only PART",
            "sweep, warps",
            "--help",
        ] {
            assert!(text.contains(needle), "missing `{needle}` in\n{text}");
        }
    }

    #[test]
    fn about_is_wrapped() {
        let text = wrap("a bb ccc dddd", 6);
        assert_eq!(text, "a bb\nccc\ndddd");
        assert_eq!(wrap("one", 2), "one");
    }

    #[test]
    fn exit_codes_follow_one_convention() {
        assert_eq!((SUCCESS, FAILED, BAD_INPUT), (0, 1, 2));
        assert_eq!(Stop::Help(String::new()).exit_code(), SUCCESS);
        assert_eq!(Stop::Bad(String::new()).exit_code(), BAD_INPUT);
        let Err(stop) = DEMO.parse(&words("--nope")) else {
            panic!()
        };
        assert_eq!(stop.exit_code(), BAD_INPUT);
    }

    #[test]
    fn free_options_are_collected_apart() {
        let sample = Command {
            free_options: Some("a parameter"),
            ..DEMO
        };
        let p = sample.parse(&words("--rate 2 --quick")).unwrap();
        assert_eq!(p.free.get("rate").map(String::as_str), Some("2"));
        assert!(p.flag("quick"));
        assert!(sample.help().contains("--PARAM VALUE"));
    }
}
