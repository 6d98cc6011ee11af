//! Fuzz-style property tests of the two readers of users' files: the TOML
//! configuration (`config::load` of a file) and the calibration JSON
//! (`diagnosis::read_calibration`), fed random bytes, random text and
//! mutations of the embedded presets and calibration (flipped bytes,
//! deleted, duplicated and inserted spans, truncation, extreme numbers,
//! dropped and duplicated keys and sections, values of another type).
//!
//! Each case is written to a file and read as a user's file is, and a file
//! that is accepted goes on along the path a command takes before it
//! simulates anything: the configuration echo, the gearbox report, the
//! lumped model and the calibration fingerprint; the calibration's round
//! trip and the detection flow on a signal. Every case runs on its own
//! thread and fails if it panics or takes longer than [`CASE_TIME_LIMIT`];
//! every error must say what is wrong: parse errors name the file and the
//! line, validation problems the key.
//!
//! Cases: 256 + 256 + 1500 for the configuration, 256 + 256 + 1500 + 200
//! for the calibration (4224 in all).

use epicyclic::Error;
use epicyclic::config::presets::PRESETS;
use epicyclic::config::{Config, ConfigSource, load};
use epicyclic::diagnosis::calibrate::sensor_fingerprint;
use epicyclic::diagnosis::{embedded_calibration, read_calibration};
use epicyclic::info::info;
use epicyclic::model::lumped_setup;
use epicyclic_diagnosis::DiagnosisError;
use epicyclic_diagnosis::calibration::Calibration;
use epicyclic_diagnosis::frequencies::FaultFrequencyMap;
use epicyclic_diagnosis::line_snr::required_duration_s;
use proptest::prelude::*;
use proptest::sample::select;
use std::ops::Range;
use std::path::Path;
use std::sync::LazyLock;
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

/// Longest a single case may take before it counts as a hang.
const CASE_TIME_LIMIT: Duration = Duration::from_secs(5);

/// Sampling rate of the embedded calibration's sensor, Hz.
const SAMPLING_RATE_HZ: f64 = 8192.0;

/// Sun speed inside the embedded calibration's range, r/min.
const SPEED_RPM: f64 = 600.0;

/// The top-level sections a validation problem may be named under (`run`
/// is the section of earlier files whose keys moved).
const SECTIONS: [&str; 9] = [
    "gearbox",
    "operating",
    "material",
    "stiffness",
    "dynamics",
    "ring",
    "sensor",
    "crack",
    "run",
];

/// Numbers put in place of a number of a TOML file: zero, negative, the
/// limits of `f64`, `u32` and `i64`, beyond them, and non-finite.
const TOML_NUMBERS: &[&str] = &[
    "0",
    "-1",
    "-0.0",
    "1e308",
    "-1e308",
    "1e309",
    "5e-324",
    "nan",
    "inf",
    "-inf",
    "4294967295",
    "4294967296",
    "9223372036854775807",
    "-9223372036854775808",
    "99999999999999999999",
];

/// Numbers put in place of a number of a JSON file: as [`TOML_NUMBERS`],
/// with the non-finite spelling other programs write (not JSON).
const JSON_NUMBERS: &[&str] = &[
    "0",
    "-1",
    "-0.0",
    "1e308",
    "-1e308",
    "1e309",
    "5e-324",
    "NaN",
    "4294967295",
    "4294967296",
    "9223372036854775807",
    "-9223372036854775808",
    "18446744073709551616",
    "99999999999999999999",
];

/// Values put in place of a TOML key's value: other types than it has.
const TOML_VALUES: &[&str] = &[
    "\"text\"",
    "\"\"",
    "\"all\"",
    "true",
    "[]",
    "[1, 2, 3]",
    "[\"a\", 1]",
    "{}",
    "{ a = 1 }",
    "1.5",
    "7",
];

/// Values put in place of a JSON key's value: other types than it has.
const JSON_VALUES: &[&str] = &[
    "\"text\"",
    "\"\"",
    "true",
    "null",
    "[]",
    "[1, 2, 3]",
    "[\"a\", 1]",
    "{}",
    "{\"a\": 1}",
    "1.5",
    "7",
];

/// The embedded calibration of the wind-testbench preset, as its file.
static CALIBRATION_JSON: LazyLock<String> = LazyLock::new(|| {
    embedded_calibration("wind-testbench")
        .unwrap()
        .unwrap()
        .to_json()
        .unwrap()
});

/// A strain-like test signal at [`SAMPLING_RATE_HZ`]: mesh tone,
/// planet-pass modulation and deterministic noise, 2 s (the embedded
/// calibration's settings need 1.9 s at [`SPEED_RPM`]).
static SIGNAL: LazyLock<Vec<f64>> = LazyLock::new(|| {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    (0..2 * SAMPLING_RATE_HZ as usize)
        .map(|i| {
            let t = i as f64 / SAMPLING_RATE_HZ;
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let noise = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            1e-5 * (1.0 + 0.3 * (2.0 * std::f64::consts::PI * 8.76 * t).sin())
                * (2.0 * std::f64::consts::PI * 218.75 * t).sin()
                + 2e-6 * noise
        })
        .collect()
});

/// One edit of a file. Positions are taken modulo the file's length, `nth`
/// modulo the number of candidates (numbers or entries) in the file.
#[derive(Debug, Clone)]
enum Edit {
    /// XOR of one byte with a non-zero mask below 0x80 (text stays text:
    /// the random-bytes tests cover the rest).
    Flip { at: usize, mask: u8 },
    /// Removal of up to `len` bytes.
    Delete { at: usize, len: usize },
    /// Up to `len` bytes repeated in place.
    Duplicate { at: usize, len: usize },
    /// The file cut at `at`.
    Truncate { at: usize },
    /// Printable characters inserted at `at`.
    Insert { at: usize, bytes: Vec<u8> },
    /// A number of the file replaced by `value`.
    Number { nth: usize, value: &'static str },
    /// An entry removed: a key, a TOML section, a JSON object or array.
    DropEntry { nth: usize },
    /// An entry repeated right after itself.
    DuplicateEntry { nth: usize },
    /// The value of a key replaced by `value`.
    Retype { nth: usize, value: &'static str },
}

/// An edit of the bytes, blind to the syntax.
fn byte_edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 1u8..0x80).prop_map(|(at, mask)| Edit::Flip { at, mask }),
        (any::<usize>(), 1usize..80).prop_map(|(at, len)| Edit::Delete { at, len }),
        (any::<usize>(), 1usize..80).prop_map(|(at, len)| Edit::Duplicate { at, len }),
        any::<usize>().prop_map(|at| Edit::Truncate { at }),
        (any::<usize>(), "[ -~\n]{1,8}").prop_map(|(at, text)| Edit::Insert {
            at,
            bytes: text.into_bytes()
        }),
    ]
}

/// An edit of a number or an entry, putting one of `numbers` for a
/// number and one of `values` for a value.
fn entry_edit(
    numbers: &'static [&'static str],
    values: &'static [&'static str],
) -> impl Strategy<Value = Edit> {
    prop_oneof![
        4 => (any::<usize>(), select(numbers))
            .prop_map(|(nth, value)| Edit::Number { nth, value }),
        3 => any::<usize>().prop_map(|nth| Edit::DropEntry { nth }),
        1 => any::<usize>().prop_map(|nth| Edit::DuplicateEntry { nth }),
        3 => (any::<usize>(), select(values))
            .prop_map(|(nth, value)| Edit::Retype { nth, value }),
    ]
}

/// An edit of either kind, two in three of a number or an entry.
fn edit(
    numbers: &'static [&'static str],
    values: &'static [&'static str],
) -> impl Strategy<Value = Edit> {
    prop_oneof![1 => byte_edit(), 2 => entry_edit(numbers, values)]
}

/// The spans of the numbers in `text` (not those inside a word).
fn number_spans(text: &[u8]) -> Vec<Range<usize>> {
    let mut spans = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let starts = text[i].is_ascii_digit()
            || (text[i] == b'-' && text.get(i + 1).is_some_and(u8::is_ascii_digit));
        let in_word =
            i > 0 && (text[i - 1].is_ascii_alphanumeric() || b"_.".contains(&text[i - 1]));
        if starts && !in_word {
            let start = i;
            i += 1;
            while i < text.len() && (text[i].is_ascii_digit() || b".eE+-_".contains(&text[i])) {
                i += 1;
            }
            spans.push(start..i);
        } else {
            i += 1;
        }
    }
    spans
}

/// Lines that hold an entry: not blank, not a comment, not a closing bracket.
fn entry_lines(lines: &[Vec<u8>]) -> Vec<usize> {
    (0..lines.len())
        .filter(|&i| {
            let t = lines[i].trim_ascii();
            !t.is_empty() && t[0] != b'#' && t[0] != b'}' && t[0] != b']'
        })
        .collect()
}

/// The lines of the entry starting at line `i`: a TOML section up to the
/// next header, a JSON object or array up to its closing line, else the line.
fn entry_block(lines: &[Vec<u8>], i: usize) -> Range<usize> {
    let t = lines[i].trim_ascii();
    if t.first() == Some(&b'[') {
        let end = (i + 1..lines.len())
            .find(|&j| lines[j].trim_ascii().first() == Some(&b'['))
            .unwrap_or(lines.len());
        return i..end;
    }
    if matches!(t.last(), Some(b'{' | b'[')) {
        let mut depth = 1usize;
        for (j, line) in lines.iter().enumerate().skip(i + 1) {
            let t = line.trim_ascii();
            if matches!(t.first(), Some(b'}' | b']')) {
                depth -= 1;
            }
            if matches!(t.last(), Some(b'{' | b'[')) {
                depth += 1;
            }
            if depth == 0 {
                return i..j + 1;
            }
        }
        return i..lines.len();
    }
    i..i + 1
}

/// `edit` applied to `text`.
fn apply(text: &mut Vec<u8>, edit: &Edit) {
    let len = text.len();
    let position = |at: usize| at % (len + 1);
    match edit {
        Edit::Flip { at, mask } => {
            if len > 0 {
                text[at % len] ^= mask;
            }
        }
        Edit::Delete { at, len: n } => {
            let start = position(*at);
            text.drain(start..(start + n).min(len));
        }
        Edit::Duplicate { at, len: n } => {
            let start = position(*at);
            let span = text[start..(start + n).min(len)].to_vec();
            text.splice(start..start, span);
        }
        Edit::Truncate { at } => text.truncate(position(*at)),
        Edit::Insert { at, bytes } => {
            let start = position(*at);
            text.splice(start..start, bytes.iter().copied());
        }
        Edit::Number { nth, value } => {
            let spans = number_spans(text);
            if !spans.is_empty() {
                let span = spans[nth % spans.len()].clone();
                text.splice(span, value.bytes());
            }
        }
        Edit::DropEntry { nth } => edit_lines(text, *nth, drop_entry),
        Edit::DuplicateEntry { nth } => edit_lines(text, *nth, duplicate_entry),
        Edit::Retype { nth, value } => {
            edit_lines(text, *nth, |lines, i, block| {
                retype_entry(lines, i, block, value)
            });
        }
    }
}

fn ends_with_comma(line: &[u8]) -> bool {
    line.trim_ascii().last() == Some(&b',')
}

/// `change` applied to the lines of `text` at the `nth` entry (its first
/// line and its block of lines); nothing if there is no entry.
fn edit_lines(
    text: &mut Vec<u8>,
    nth: usize,
    change: impl FnOnce(&mut Vec<Vec<u8>>, usize, Range<usize>),
) {
    let mut lines: Vec<Vec<u8>> = text.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect();
    let entries = entry_lines(&lines);
    if entries.is_empty() {
        return;
    }
    let i = entries[nth % entries.len()];
    let block = entry_block(&lines, i);
    change(&mut lines, i, block);
    *text = lines.join(&b'\n');
}

fn drop_entry(lines: &mut Vec<Vec<u8>>, i: usize, block: Range<usize>) {
    // the last member of a JSON object has no comma: the one before it
    // loses its own, so that the file stays JSON
    let last_member = !ends_with_comma(&lines[block.end - 1]);
    if last_member && i > 0 && ends_with_comma(&lines[i - 1]) {
        let before = &mut lines[i - 1];
        if let Some(comma) = before.iter().rposition(|&b| b == b',') {
            before.remove(comma);
        }
    }
    lines.drain(block);
}

fn duplicate_entry(lines: &mut Vec<Vec<u8>>, _: usize, block: Range<usize>) {
    let copy = lines[block.clone()].to_vec();
    lines.splice(block.end..block.end, copy);
}

/// The value of the key on line `i` (a one-line entry) replaced by `value`.
fn retype_entry(lines: &mut [Vec<u8>], i: usize, block: Range<usize>, value: &str) {
    let line = &lines[i];
    let header = line.trim_ascii().first() == Some(&b'[');
    let separator = line.iter().position(|&b| b == b'=' || b == b':');
    if let Some(at) = separator.filter(|_| block.len() == 1 && !header) {
        let mut new = line[..=at].to_vec();
        new.push(b' ');
        new.extend_from_slice(value.as_bytes());
        if ends_with_comma(line) {
            new.push(b',');
        }
        lines[i] = new;
    }
}

/// `bytes` written to a temporary file with the extension `extension`.
fn temporary_file(bytes: &[u8], extension: &str) -> tempfile::NamedTempFile {
    let mut file = tempfile::Builder::new()
        .prefix("reader-fuzz-")
        .suffix(extension)
        .tempfile()
        .unwrap();
    std::io::Write::write_all(&mut file, bytes).unwrap();
    file
}

/// Runs `case` on its own thread: its outcome, or what went wrong if it
/// panicked or took longer than [`CASE_TIME_LIMIT`].
fn bounded(case: impl FnOnce() -> Result<(), String> + Send + 'static) -> Result<(), String> {
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = send.send(case());
    });
    match receive.recv_timeout(CASE_TIME_LIMIT) {
        Ok(outcome) => outcome,
        Err(RecvTimeoutError::Timeout) => Err(format!("no answer within {CASE_TIME_LIMIT:?}")),
        Err(RecvTimeoutError::Disconnected) => Err("panicked".to_string()),
    }
}

/// The message of `error` followed by those of its sources.
fn full_message(error: &dyn std::error::Error) -> String {
    let mut text = error.to_string();
    let mut cause = error.source();
    while let Some(inner) = cause {
        text.push_str(": ");
        text.push_str(&inner.to_string());
        cause = inner.source();
    }
    text
}

fn ensure(condition: bool, what: impl FnOnce() -> String) -> Result<(), String> {
    if condition { Ok(()) } else { Err(what()) }
}

/// An error of reading a configuration file says what is wrong: an
/// unreadable file names the file and the reason, a parse error the file
/// and the line, a validation problem a key of one of the [`SECTIONS`]
/// and the requirement.
fn check_config_error(error: &Error, path: &Path) -> Result<(), String> {
    let text = full_message(error);
    let shown = path.display().to_string();
    match error {
        Error::Io { path: read, source } => {
            ensure(read == path && !source.to_string().is_empty(), || {
                format!("the read error does not name the file and the reason: {text}")
            })
        }
        Error::Parse { origin, message } => {
            ensure(*origin == shown && message.contains("line "), || {
                format!("the parse error does not name the file and the line: {text}")
            })
        }
        Error::InvalidConfig { origin, problems } => {
            ensure(*origin == shown && !problems.is_empty(), || {
                format!("the validation error does not name the file or has no problem: {text}")
            })?;
            for problem in problems {
                let section = problem.field.split('.').next().unwrap_or_default();
                ensure(
                    SECTIONS.contains(&section) && !problem.requirement.trim().is_empty(),
                    || format!("the problem does not name a key and what it needs: {problem}"),
                )?;
            }
            Ok(())
        }
        _ => Err(format!("unexpected error reading a configuration: {text}")),
    }
}

/// An error of a step after a configuration was accepted says something.
fn check_later_error(step: &str, error: &Error) -> Result<(), String> {
    let text = full_message(error);
    ensure(!text.trim().is_empty(), || {
        format!("{step}: an empty error")
    })
}

/// A configuration file as a command reads it: loaded and validated, and
/// if accepted, echoed and read back unchanged, its gearbox report, lumped
/// model and calibration fingerprint built (whichever it has the sections
/// for); every error said.
fn read_config_file(path: &Path) -> Result<(), String> {
    let config = match load(&ConfigSource::File(path.to_path_buf())) {
        Ok(config) => config,
        Err(error) => return check_config_error(&error, path),
    };
    let echo = config
        .to_toml_string()
        .map_err(|e| format!("an accepted configuration cannot be echoed: {e}"))?;
    let mut again = Config::from_toml_str(&echo, &config.origin)
        .map_err(|e| format!("the echo of an accepted configuration is refused: {e}\n{echo}"))?;
    again.origin = config.origin.clone();
    ensure(again == config, || {
        format!("the echo reads back as another configuration:\n{echo}")
    })?;
    ensure(again.validate().is_ok(), || {
        format!("the echo of an accepted configuration is invalid:\n{echo}")
    })?;
    if config.gearbox.is_some() && config.operating.is_some() {
        info(&config).map_or_else(|e| check_later_error("the gearbox report", &e), |_| Ok(()))?;
    }
    if config.gearbox.is_some() {
        sensor_fingerprint(&config, 1, SAMPLING_RATE_HZ)
            .map_or_else(|e| check_later_error("the fingerprint", &e), |_| Ok(()))?;
    }
    lumped_setup(&config).map_or_else(|e| check_later_error("the lumped model", &e), |_| Ok(()))
}

/// An error of reading a calibration file says what is wrong: an
/// unreadable file names the file and the reason, a parse error the file
/// and the line, a validation error the field and what it must be.
fn check_calibration_error(error: &Error, path: &Path) -> Result<(), String> {
    let text = full_message(error);
    let shown = path.display().to_string();
    let named = match error {
        Error::Io { path: read, source } => read == path && !source.to_string().is_empty(),
        Error::Diagnosis(DiagnosisError::Json { what, message }) => {
            what.contains(&shown) && message.contains("line ")
        }
        Error::Diagnosis(DiagnosisError::OutOfRange { field, allowed, .. }) => {
            !field.trim().is_empty() && !allowed.trim().is_empty()
        }
        Error::Diagnosis(DiagnosisError::Calibration { field, message }) => {
            !field.trim().is_empty() && !message.trim().is_empty()
        }
        Error::Diagnosis(DiagnosisError::NonMonotoneCurve { curve, .. }) => {
            !curve.trim().is_empty()
        }
        Error::Diagnosis(DiagnosisError::Gear(_)) => !text.trim().is_empty(),
        _ => return Err(format!("unexpected error reading a calibration: {text}")),
    };
    ensure(named, || {
        format!("the error does not say what is wrong: {text}")
    })
}

/// How far an accepted calibration goes in [`read_calibration_file`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum CalibrationUse {
    /// The checks of the detection flow before it analyses a signal.
    Checks,
    /// Those checks, then the detection flow on [`SIGNAL`].
    Diagnosis,
}

/// A calibration file as `epicyclic diagnose` reads it: read and
/// validated, and if accepted, written and read back unchanged, then
/// `use_` with it for the wind-testbench gearbox at [`SPEED_RPM`] (the
/// steps before the model-based test simulates); every error said.
fn read_calibration_file(path: &Path, use_: CalibrationUse) -> Result<(), String> {
    let calibration = match read_calibration(path) {
        Ok(calibration) => calibration,
        Err(error) => return check_calibration_error(&error, path),
    };
    let json = calibration
        .to_json()
        .map_err(|e| format!("an accepted calibration cannot be written: {e}"))?;
    let again = Calibration::from_json(&json)
        .map_err(|e| format!("an accepted calibration, written, is refused: {e}\n{json}"))?;
    ensure(again == calibration, || {
        format!("the written calibration reads back as another one:\n{json}")
    })?;
    let config = load(&ConfigSource::Preset("wind-testbench".to_string())).unwrap();
    let fingerprint = sensor_fingerprint(&config, 1, SAMPLING_RATE_HZ).unwrap();
    let applicable = calibration
        .check_applicable(&fingerprint, SPEED_RPM)
        .and_then(|()| {
            FaultFrequencyMap::at_sun_speed(
                &fingerprint.train,
                SPEED_RPM,
                &calibration.settings.map,
            )
        });
    let map = match applicable {
        Ok(map) => map,
        Err(error) => return check_later_error("the detection flow", &error.into()),
    };
    // `None` is the analysis's own error (too few sun-fault lines); a
    // duration must be one a signal's length can be compared with
    if let Some(required) = required_duration_s(&map, &calibration.settings) {
        ensure(!required.is_nan() && required > 0.0, || {
            format!("the calibration needs a signal of {required} s")
        })?;
    }
    match use_ {
        CalibrationUse::Checks => Ok(()),
        CalibrationUse::Diagnosis => calibration
            .diagnose(&SIGNAL, &fingerprint, SPEED_RPM)
            .map_or_else(
                |e| check_later_error("the detection flow", &e.into()),
                |_| Ok(()),
            ),
    }
}

/// The configuration reader run on `bytes` within the time limit.
fn config_case(bytes: &[u8]) -> Result<(), TestCaseError> {
    let file = temporary_file(bytes, ".toml");
    bounded(move || read_config_file(file.path())).map_err(TestCaseError::fail)
}

/// The calibration reader run on `bytes` within the time limit.
fn calibration_case(bytes: &[u8], use_: CalibrationUse) -> Result<(), TestCaseError> {
    let file = temporary_file(bytes, ".json");
    bounded(move || read_calibration_file(file.path(), use_)).map_err(TestCaseError::fail)
}

/// `base` with `edits` applied in turn.
fn mutated(base: &str, edits: &[Edit]) -> Vec<u8> {
    let mut bytes = base.as_bytes().to_vec();
    for edit in edits {
        apply(&mut bytes, edit);
    }
    bytes
}

/// The settings of a fuzz test of `cases` cases: no files of failing
/// inputs (a failure found becomes a test of its own) and at most a
/// minute of shrinking.
fn fuzz_config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        max_shrink_time: 60_000,
        ..ProptestConfig::default()
    }
}

/// Text made of the characters of TOML, so that the parser gets past the
/// first few bytes.
fn toml_like_text() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<String>(),
        "([a-z_]{1,12} ?= ?(-?[0-9.e]{1,6}|\"[a-z ]{0,6}\"|true|\\[[0-9, ]{0,8}\\])?\n|\\[{1,2}[a-z_.]{0,10}\\]{0,2}\n|[#={}\\[\\],.\"' \n]){0,40}",
    ]
}

/// Text made of the characters of JSON, so that the parser gets past the
/// first few bytes.
fn json_like_text() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<String>(),
        "(\"[a-z_]{1,12}\" ?: ?|-?[0-9.eE]{1,6}|\"[a-z ]{0,6}\"|true|null|[{}\\[\\],: \n]){0,60}",
    ]
}

proptest! {
    #![proptest_config(fuzz_config(256))]

    /// Random bytes (256 cases, up to 1 KiB) are read by the configuration
    /// reader without a panic or a hang, and any error is named.
    #[test]
    fn config_reader_names_the_error_in_random_bytes(
        bytes in proptest::collection::vec(any::<u8>(), 0..1024)
    ) {
        config_case(&bytes)?;
    }

    /// Random text (256 cases: any Unicode, or TOML-like tokens) is read
    /// by the configuration reader without a panic or a hang, and any
    /// error is named.
    #[test]
    fn config_reader_names_the_error_in_random_text(text in toml_like_text()) {
        config_case(text.as_bytes())?;
    }

    /// Random bytes (256 cases, up to 1 KiB) are read by the calibration
    /// reader without a panic or a hang, and any error is named.
    #[test]
    fn calibration_reader_names_the_error_in_random_bytes(
        bytes in proptest::collection::vec(any::<u8>(), 0..1024)
    ) {
        calibration_case(&bytes, CalibrationUse::Checks)?;
    }

    /// Random text (256 cases: any Unicode, or JSON-like tokens) is read
    /// by the calibration reader without a panic or a hang, and any error
    /// is named.
    #[test]
    fn calibration_reader_names_the_error_in_random_text(text in json_like_text()) {
        calibration_case(text.as_bytes(), CalibrationUse::Checks)?;
    }
}

proptest! {
    #![proptest_config(fuzz_config(1500))]

    /// The embedded presets with one to three edits (1500 cases) are read,
    /// validated and, when accepted, echoed, reported and modelled without
    /// a panic or a hang, every error named.
    #[test]
    fn config_reader_names_the_error_in_mutated_presets(
        preset in 0..PRESETS.len(),
        edits in proptest::collection::vec(edit(TOML_NUMBERS, TOML_VALUES), 1..4),
    ) {
        config_case(&mutated(PRESETS[preset].text, &edits))?;
    }

    /// The embedded wind-testbench calibration with one to three edits
    /// (1500 cases) is read, validated and, when accepted, written back and
    /// checked against the gearbox and speed without a panic or a hang,
    /// every error named.
    #[test]
    fn calibration_reader_names_the_error_in_mutated_calibrations(
        edits in proptest::collection::vec(edit(JSON_NUMBERS, JSON_VALUES), 1..4),
    ) {
        calibration_case(&mutated(&CALIBRATION_JSON, &edits), CalibrationUse::Checks)?;
    }
}

proptest! {
    #![proptest_config(fuzz_config(200))]

    /// The embedded wind-testbench calibration with one or two edits of
    /// its numbers and entries (200 cases; the signal analysis makes each
    /// accepted one cost tens of milliseconds) is, when accepted, used for
    /// the detection flow on a signal without a panic or a hang, every
    /// error named.
    #[test]
    fn mutated_calibrations_diagnose_or_name_the_error(
        edits in proptest::collection::vec(entry_edit(JSON_NUMBERS, JSON_VALUES), 1..3),
    ) {
        calibration_case(&mutated(&CALIBRATION_JSON, &edits), CalibrationUse::Diagnosis)?;
    }
}

/// The unedited presets and calibration are accepted and go the whole way
/// through the steps the fuzz tests take, so that the mutations start
/// from files that reach every step.
#[test]
fn the_unedited_files_are_accepted() {
    for preset in PRESETS {
        let file = temporary_file(preset.text.as_bytes(), ".toml");
        let config = load(&ConfigSource::File(file.path().to_path_buf())).unwrap();
        if config.gearbox.is_some() {
            info(&config).unwrap();
            sensor_fingerprint(&config, 1, SAMPLING_RATE_HZ).unwrap();
        }
        lumped_setup(&config).unwrap();
        read_config_file(file.path()).unwrap();
    }
    let file = temporary_file(CALIBRATION_JSON.as_bytes(), ".json");
    let calibration = read_calibration(file.path()).unwrap();
    let config = load(&ConfigSource::Preset("wind-testbench".to_string())).unwrap();
    let fingerprint = sensor_fingerprint(&config, 1, SAMPLING_RATE_HZ).unwrap();
    calibration
        .diagnose(&SIGNAL, &fingerprint, SPEED_RPM)
        .unwrap();
    read_calibration_file(file.path(), CalibrationUse::Diagnosis).unwrap();
}

/// Regression (found by the mutated presets): `planets = 4294967295` in
/// `[dynamics.lumped]` passed validation, and building the lumped model
/// then asked for that many planets, an allocation of 64 GiB that aborts
/// the program; the count is now refused, named by its key.
#[test]
fn a_huge_lumped_planet_count_is_refused_with_its_key() {
    let preset = PRESETS
        .iter()
        .find(|p| p.name == "lin-parker-1999")
        .unwrap();
    let text = preset
        .text
        .replace("planets = 4\n", "planets = 4294967295\n");
    assert_ne!(text, preset.text);
    let file = temporary_file(text.as_bytes(), ".toml");
    let error = load(&ConfigSource::File(file.path().to_path_buf())).unwrap_err();
    let message = error.to_string();
    assert!(
        message.contains("dynamics.lumped.planets = 4294967295: must be between 1 and 32"),
        "{message}"
    );
    check_config_error(&error, file.path()).unwrap();
}
