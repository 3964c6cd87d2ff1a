//! PX4 ULog import (issue 19): a real PX4 flight (data/px4) comes out in quadsim's frames,
//! which the flight's own physics checks: the velocities are the rates of the position, the
//! body rates those of the attitude, and the accelerometer reads gravity upward. Damaged logs
//! are refused by what is wrong, and never panic.

use crate::common::{central_rates as rates, fit_line, flightlog_cmd, scratch, text};
use quadsim::flightlog::{import_ulog, FlightLog, UlogOptions};
use rand::{Rng, SeedableRng};
use std::path::PathBuf;

fn fixture() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/px4/esc_status_log.ulg")
}

fn col<'a>(log: &'a FlightLog, name: &str) -> &'a [f64] {
    log.column(name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

#[test]
fn a_px4_flight_imports_in_quadsims_frames() {
    let dir = scratch("flightlog_ulog");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let out = dir.join("px4.csv");
    let o = flightlog_cmd(&[
        "import",
        fixture().to_str().expect("utf-8"),
        "--format",
        "ulog",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let log = FlightLog::read(&out).expect("reads");
    let direct = import_ulog(&fixture(), &UlogOptions::default()).expect("imports");
    // The CSV's shortest decimals read back exact (NaN where a topic has not begun; -0
    // written as 0).
    assert_eq!(log.t_s(), direct.t_s());
    for (a, b) in log.columns().iter().zip(direct.columns()) {
        assert_eq!(a.name, b.name);
        let same = a
            .values
            .iter()
            .zip(&b.values)
            .all(|(x, y)| x == y || (x.is_nan() && y.is_nan()));
        assert!(same, "{} differs from the import", a.name);
    }
    for name in [
        "pwm1", "pwm2", "pwm3", "pwm4", "vbat_v", "x", "y", "z", "vx", "vy", "vz", "qw", "roll",
        "pitch", "yaw", "p", "q", "r", "ax", "ay", "az",
    ] {
        assert!(
            log.column(name).is_some(),
            "{name}: {:?}",
            log.standard_columns()
        );
    }
    let t = log.t_s();
    // Up is +z: the flight climbs to 16 m above its start and comes back down.
    let z = col(&log, "z");
    let top = z.iter().cloned().fold(f64::NAN, f64::max);
    assert!(top > 15.0, "highest z {top}");
    // Each earth velocity is its position's rate: slope 1 and a close correlation. The
    // position and velocity are PX4's estimates, differenced over 0.2 s here (measured
    // slopes 1.017, 1.019, 1.027, correlations 0.999, 0.997, 0.969); 10% on the slope and
    // 0.9 on the correlation leave room for that, and a sign or axis wrong gives -1 or 0.
    for (p, v) in [("x", "vx"), ("y", "vy"), ("z", "vz")] {
        let (d, at) = rates(t, col(&log, p), col(&log, v));
        let (slope, r) = fit_line(&at, &d);
        assert!(
            (slope - 1.0).abs() < 0.1 && r > 0.9,
            "{p}: d{p}/dt = {slope} {v}, r = {r}"
        );
    }
    // The body rates are the attitude's (p = roll rate, q = pitch rate, r = yaw rate to
    // first order in the small angles of this flight). The rows are this log's 10 Hz
    // motor outputs, and the attitude moves faster than that: its rate differenced over
    // 0.2 s comes out attenuated (measured slopes 0.40, 0.73, 0.81 with correlations 0.57,
    // 0.82, 0.89). A sign wrong gives a negative slope, an axis swapped a correlation near
    // 0: a slope of 0.3 to 1.3 and a correlation above 0.5 tell those apart.
    for (angle, w) in [("roll", "p"), ("pitch", "q"), ("yaw", "r")] {
        let (d, at) = rates(t, col(&log, angle), col(&log, w));
        let keep: Vec<usize> = (0..d.len()).filter(|k| d[*k].abs() < 3.0).collect();
        let d: Vec<f64> = keep.iter().map(|k| d[*k]).collect();
        let at: Vec<f64> = keep.iter().map(|k| at[*k]).collect();
        let (slope, r) = fit_line(&at, &d);
        assert!(
            (0.3..1.3).contains(&slope) && r > 0.5,
            "{angle}: slope {slope} on {w}, r = {r}"
        );
    }
    // The accelerometer reads the specific force, +g along body z in level flight: over the
    // whole flight its mean is g (the climb and descent start and stop at rest) plus what
    // the drag of the climb and descent and the vibration leave in 10 Hz snapshots
    // (measured 10.43 m/s², 6% above g). A sign wrong gives -g, G taken for m/s² 1: within
    // 20% of g tells the frame and the unit.
    let az: Vec<f64> = col(&log, "az")
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let mean = az.iter().sum::<f64>() / az.len() as f64;
    assert!((mean - 9.81).abs() < 0.2 * 9.81, "mean az {mean}");
}

#[test]
fn damaged_ulogs_are_refused_by_what_is_wrong_and_never_panic() {
    let dir = scratch("flightlog_ulog_bad");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let bytes = std::fs::read(fixture()).expect("fixture");
    let write = |name: &str, b: &[u8]| {
        let p = dir.join(name);
        std::fs::write(&p, b).expect("write");
        p
    };
    let import = |p: &PathBuf, extra: &[&str]| {
        let out = dir.join("out.csv");
        let _ = std::fs::remove_file(&out);
        let mut args = vec![
            "import",
            p.to_str().expect("utf-8"),
            "--format",
            "ulog",
            "--out",
            out.to_str().expect("utf-8"),
        ];
        args.extend(extra);
        let o = flightlog_cmd(&args);
        (o, out.exists())
    };
    let empty = write("empty.ulg", b"");
    let text_file = write("notes.ulg", b"not a ULog at all\n");
    let cut = write("cut.ulg", &bytes[..bytes.len() / 2]);
    for (p, needle) in [
        (&empty, "empty.ulg"),
        (&text_file, "notes.ulg"),
        (&cut, "--keep-partial"),
    ] {
        let (o, wrote) = import(p, &[]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{p:?}: {err}");
        assert!(err.contains(needle), "{p:?}: {err}");
        assert!(!wrote, "{p:?} wrote a table");
    }
    // A log cut in half keeps its first half with --keep-partial.
    let (o, wrote) = import(&cut, &["--keep-partial"]);
    assert!(o.status.success() && wrote, "{}", text(&o.stderr));
    // Seeded random damage (bytes overwritten, the file cut): every case exits 0 or 1 with
    // a message, never 101 (a panic), and writes a table only when it succeeds.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(19);
    for case in 0..60 {
        let mut b = bytes.clone();
        for _ in 0..rng.random_range(1..20) {
            let at = rng.random_range(0..b.len());
            b[at] = rng.random();
        }
        let keep = rng.random_range(b.len() / 4..=b.len());
        b.truncate(keep);
        let p = write("damaged.ulg", &b);
        let (o, wrote) = import(&p, &["--keep-partial"]);
        let err = text(&o.stderr);
        assert!(!err.contains("panicked"), "case {case}: {err}");
        match o.status.code() {
            Some(0) => assert!(wrote, "case {case}"),
            Some(1) => assert!(!wrote && err.starts_with("error:"), "case {case}: {err}"),
            c => panic!("case {case}: exit {c:?}: {err}"),
        }
    }
}

/// The fixture with its first parameter (P) record's key length set past the record's end:
/// px4-ulog 0.6.1 indexes that key without a check and panics.
fn with_overlong_parameter_key() -> (Vec<u8>, usize) {
    let mut b = std::fs::read(fixture()).expect("fixture");
    let mut at = 16; // the ULog header
    loop {
        let size = usize::from(u16::from_le_bytes([b[at], b[at + 1]]));
        if b[at + 2] == b'P' {
            b[at + 3] = 255;
            return (b, at);
        }
        at += 3 + size;
    }
}

#[test]
fn a_record_the_parser_would_read_past_is_refused_by_its_offset() {
    // Before issue 30 this file reached the parser, which panicked; the panic was caught by
    // swapping the process's panic hook. Now the record is refused before the parser runs,
    // by what is wrong and where, with --keep-partial too (the record is damage in the
    // file's definitions, before any data).
    let (bytes, at) = with_overlong_parameter_key();
    let dir = scratch("flightlog_ulog_bad_key");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let p = dir.join("bad_key.ulg");
    std::fs::write(&p, &bytes).expect("write");
    for options in [
        UlogOptions::default(),
        UlogOptions::default().with(|o| o.keep_partial = true),
    ] {
        let e = import_ulog(&p, &options).expect_err("refused").to_string();
        assert!(
            e.contains("parameter (P) record") && e.contains(&format!("at byte {at}")),
            "{e}"
        );
    }
}

#[test]
fn a_ulog_import_leaves_the_process_panic_hook_alone() {
    // A panic hook is the whole process's: the test sets its own in a child process of this
    // test binary, where no other test runs. There, two threads import the fixture and the
    // file the parser used to panic on, over and over, while a third panics (and catches
    // it) again and again: every one of its panics must reach the hook. Swapping the hook
    // around the parser, as the importer did before issue 30, loses those that fall in the
    // window, and two imports at once can leave the silent hook in place for good.
    const CHILD: &str = "QUADSIM_PANIC_HOOK_CHILD";
    if std::env::var_os(CHILD).is_none() {
        let out = std::process::Command::new(std::env::current_exe().expect("test binary"))
            .args([
                "--exact",
                "flightlog_ulog::a_ulog_import_leaves_the_process_panic_hook_alone",
                "--test-threads=1",
                "--nocapture",
            ])
            .env(CHILD, "1")
            .output()
            .expect("the child runs");
        assert!(
            out.status.success() && text(&out.stdout).contains("1 passed"),
            "{}\n{}",
            text(&out.stdout),
            text(&out.stderr)
        );
        return;
    }
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    static SEEN: AtomicUsize = AtomicUsize::new(0);
    std::panic::set_hook(Box::new(|_| {
        SEEN.fetch_add(1, Ordering::SeqCst);
    }));
    let dir = scratch("flightlog_ulog_hook");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let bad = dir.join("bad_key.ulg");
    std::fs::write(&bad, with_overlong_parameter_key().0).expect("write");
    let done = AtomicBool::new(false);
    let thrown = std::thread::scope(|s| {
        let importers: Vec<_> = (0..2)
            .map(|_| {
                s.spawn(|| {
                    for _ in 0..10 {
                        assert!(import_ulog(&fixture(), &UlogOptions::default()).is_ok());
                        assert!(import_ulog(&bad, &UlogOptions::default()).is_err());
                    }
                })
            })
            .collect();
        let panicker = s.spawn(|| {
            let mut n = 0usize;
            while !done.load(Ordering::SeqCst) {
                let _ = std::panic::catch_unwind(|| panic!("deliberate"));
                n += 1;
            }
            n
        });
        for i in importers {
            i.join().expect("imports");
        }
        done.store(true, Ordering::SeqCst);
        panicker.join().expect("counts")
    });
    let _ = std::panic::take_hook();
    assert!(thrown > 0);
    assert_eq!(
        SEEN.load(Ordering::SeqCst),
        thrown,
        "panics lost by the hook"
    );
}
