//! Real flight logs (issue 19): the Crazyflie uSD importer decodes the vendored CrazyPAD
//! logs to exactly the values of Bitcraze's reference decoder, refuses damaged logs with the
//! byte offset and never panics, and its table converts units and frames as documented.

use crate::common::{crazypad, files_in, flightlog_cmd, read_csv, scratch, text};
use quadsim::flightlog::{
    decode_cfusd, CfusdError, CfusdLog, CfusdOptions, Column, FlightLog, TableError,
};
use rand::{Rng, SeedableRng};
use sha2::{Digest, Sha256};

fn bytes(rel: &str) -> Vec<u8> {
    std::fs::read(crazypad().join(rel)).expect("a vendored log")
}

fn decode(b: &[u8]) -> Result<CfusdLog, CfusdError> {
    decode_cfusd(b, &CfusdOptions::default())
}

/// SHA-256 of values as little-endian f64, as scripts/cfusd_reference.py hashes numpy's.
fn sha(values: &[f64]) -> String {
    let mut h = Sha256::new();
    for v in values {
        h.update(v.to_le_bytes());
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

#[test]
fn the_usd_importer_gives_exactly_the_reference_decoders_values() {
    // data/crazypad/reference.json holds, for every vendored log, what Bitcraze's
    // cfusdlog.py decodes: per event type and variable (and the timestamps, in ms) the
    // count, the first and last value and a SHA-256 of every value as float64. Equal hashes
    // are every value equal bit for bit: no tolerance, since both read the same bits.
    let reference: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(crazypad().join("reference.json")).expect("reference.json"),
    )
    .expect("JSON");
    let files = reference["files"].as_object().expect("files");
    assert_eq!(files.len(), 8, "six motor and two controller logs");
    let mut checked = 0;
    for (rel, events) in files {
        let log = decode(&bytes(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"));
        assert_eq!(log.version, 2, "{rel}");
        let events = events.as_object().expect("events");
        assert_eq!(
            log.events
                .iter()
                .map(|e| e.name.as_str())
                .collect::<Vec<_>>(),
            events.keys().map(String::as_str).collect::<Vec<_>>(),
            "{rel}: the event types with records"
        );
        for e in &log.events {
            let vars = events[&e.name].as_object().expect("variables");
            assert_eq!(vars.len(), e.variables.len() + 1, "{rel} {}", e.name);
            let mine = std::iter::once(("timestamp", &e.timestamps_ms))
                .chain(e.variables.iter().map(|v| (v.name.as_str(), &v.values)));
            for (name, values) in mine {
                let r = &vars[name];
                // (The JSON's first and last values are for a reader: serde_json's default
                // float parsing may round them by an ulp, so the hash is what is compared.)
                assert_eq!(
                    values.len() as u64,
                    r["count"].as_u64().expect("count"),
                    "{rel} {name}"
                );
                assert_eq!(
                    sha(values),
                    r["sha256"].as_str().expect("sha"),
                    "{rel} {name}"
                );
                checked += 1;
            }
        }
    }
    // 6 motor logs of 21 columns and 2 controller logs of 20 (the timestamps included).
    assert_eq!(checked, 6 * 21 + 2 * 20);
}

#[test]
fn damaged_usd_logs_are_refused_with_where_and_why() {
    let good = bytes("motor_data/E8_log00");
    let n = good.len();
    let with_crc = |mut b: Vec<u8>| {
        let end = b.len() - 4;
        let crc = crc32fast::hash(&b[..end]).to_le_bytes();
        b[end..].copy_from_slice(&crc);
        b
    };
    // Empty, and shorter than a header and its CRC.
    assert_eq!(decode(&[]), Err(CfusdError::TooShort { len: 0 }));
    assert_eq!(decode(&good[..8]), Err(CfusdError::TooShort { len: 8 }));
    // Not a uSD log.
    let mut png = good.clone();
    png[0] = 0x89;
    assert_eq!(decode(&png), Err(CfusdError::Magic { found: 0x89 }));
    // One bit flipped anywhere, in the header, a record or the CRC itself: the CRC-32 catches
    // every single-bit error.
    for at in [1, 40, n / 2, n - 5, n - 1] {
        let mut b = good.clone();
        b[at] ^= 0x10;
        assert!(
            matches!(decode(&b), Err(CfusdError::Crc { .. })),
            "flip at {at}"
        );
    }
    // Truncated: the CRC no longer matches; decoded anyway, the last record is cut and the
    // error names its byte (the records are 88 bytes: 10 of id and timestamp, 78 of data).
    let cut = &good[..n - 50];
    assert!(matches!(decode(cut), Err(CfusdError::Crc { .. })));
    let unchecked = CfusdOptions::default().with(|o| o.check_crc = false);
    match decode_cfusd(cut, &unchecked) {
        Err(CfusdError::Truncated { offset, what }) => {
            assert!(offset < n - 54 && offset + 88 > n - 54, "offset {offset}");
            assert!(what.contains("'fixedFrequency' record"), "{what}");
        }
        other => panic!("{other:?}"),
    }
    // A version the format does not have, and a record of an undeclared event id, each with
    // a correct CRC, so that the parser itself must refuse them.
    let mut v3 = good.clone();
    v3[1] = 3;
    assert_eq!(decode(&with_crc(v3)), Err(CfusdError::Version(3)));
    let log = decode(&good).expect("decodes");
    let header = n - 4 - 88 * log.events[0].timestamps_ms.len();
    let mut stray = good.clone();
    stray[header] = 0x7F;
    assert_eq!(
        decode(&with_crc(stray)),
        Err(CfusdError::UnknownEvent {
            offset: header,
            id: 0x7F | (good[header + 1] as u16) << 8
        })
    );
    // A variable's name without its (T).
    let at = good
        .windows(9)
        .position(|w| w == b"motor.m1(")
        .expect("a variable")
        + 8;
    let mut untyped = good.clone();
    untyped[at] = b'_';
    match decode(&with_crc(untyped)) {
        Err(CfusdError::BadHeader { offset, why }) => {
            assert_eq!(offset, at - 8);
            assert!(why.contains("is not NAME(T)"), "{why}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn random_corruptions_never_panic_and_a_checked_decode_refuses_each() {
    // 3,000 seeded corruptions of a vendored log: bytes overwritten, bit flips, bytes
    // inserted or removed, and truncations, each decoded with the CRC checked and without.
    // No input may panic. With the check, every corrupted log is refused (a random change
    // escapes a CRC-32 with probability 2^-32: with 3,000 cases a false pass has odds of
    // about 1e-6, and the seed is fixed). Without it, whatever decodes has whole records.
    let good = bytes("controller_data/E9_log00");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(19);
    let (mut refused, mut decoded) = (0, 0);
    for case in 0..3000 {
        let mut b = good.clone();
        match case % 5 {
            0 => {
                let at = rng.random_range(0..b.len());
                b[at] = b[at].wrapping_add(rng.random_range(1..=255));
            }
            1 => {
                let at = rng.random_range(0..b.len());
                b[at] ^= 1 << rng.random_range(0..8);
                // Most flips land in records; half of them go to the header's first 400 bytes.
                if case % 2 == 0 {
                    let h = rng.random_range(0..400);
                    b[h] ^= 1 << rng.random_range(0..8);
                }
            }
            2 => {
                let at = rng.random_range(0..b.len());
                for _ in 0..rng.random_range(1..20) {
                    b.insert(at, rng.random());
                }
            }
            3 => {
                let at = rng.random_range(0..b.len());
                let len = rng.random_range(1..40).min(b.len() - at);
                b.drain(at..at + len);
            }
            _ => b.truncate(rng.random_range(0..b.len())),
        }
        let checked = std::panic::catch_unwind(|| decode(&b));
        let unchecked = std::panic::catch_unwind(|| {
            decode_cfusd(&b, &CfusdOptions::default().with(|o| o.check_crc = false))
        });
        let (Ok(checked), Ok(unchecked)) = (checked, unchecked) else {
            panic!("case {case} panicked");
        };
        if b != good {
            assert!(
                checked.is_err(),
                "case {case}: a corrupted log passed its CRC"
            );
            refused += 1;
        }
        if let Ok(log) = unchecked {
            for e in &log.events {
                for v in &e.variables {
                    assert_eq!(v.values.len(), e.timestamps_ms.len(), "case {case}");
                }
            }
            decoded += 1;
        }
    }
    // Both paths were exercised: most corruptions refused, some decoded without the check.
    assert!(
        refused > 2900 && decoded > 100,
        "{refused} refused, {decoded} decoded"
    );
}

#[test]
fn the_import_converts_units_and_frames_and_keeps_the_firmware_columns() {
    let dir = scratch("flightlog_import");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let out = dir.join("E8_log00.csv");
    let o = flightlog_cmd(&[
        crazypad()
            .join("motor_data/E8_log00")
            .to_str()
            .expect("utf-8"),
        "--format",
        "cfusd",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    // The subcommand goes first.
    assert!(!o.status.success());
    let o = flightlog_cmd(&[
        "import",
        crazypad()
            .join("motor_data/E8_log00")
            .to_str()
            .expect("utf-8"),
        "--format",
        "cfusd",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let log = FlightLog::read(&out).expect("reads back");
    let get = |name: &str| log.column(name).unwrap_or_else(|| panic!("{name}"));
    // t in s from the ms timestamps, 100 Hz (the deck's fixed frequency, ±2 ms of jitter).
    let t = log.t_s();
    assert_eq!(t.len(), 2604);
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    assert!((dt - 0.00989).abs() < 2e-4, "{dt}");
    // Every firmware variable is kept under its name, and the standard columns are its
    // conversions: exactly the scale each names (degrees to radians, mV to V).
    // The Crazyflie's motors M1 (front right) .. M4 (front left, clockwise from above) are
    // quadsim's rotors 2, 1, 4, 3 (from the rear right, counter-clockwise).
    for (rotor, motor) in [(1, 2), (2, 1), (3, 4), (4, 3)] {
        assert_eq!(
            get(&format!("pwm{rotor}")),
            get(&format!("pwm.m{motor}_pwm"))
        );
    }
    for (standard, firmware, scale) in [
        ("vbat_v", "pm.vbatMV", 1e-3),
        ("roll", "stateEstimate.roll", std::f64::consts::PI / 180.0),
        ("yaw", "stateEstimate.yaw", std::f64::consts::PI / 180.0),
        ("x", "stateEstimate.x", 1.0),
        ("vz", "stateEstimate.vz", 1.0),
    ] {
        let (s, f) = (get(standard), get(firmware));
        assert!(s.iter().zip(f).all(|(s, f)| *s == f * scale), "{standard}");
    }
    assert_eq!(
        log.standard_columns(),
        [
            "pwm1", "pwm2", "pwm3", "pwm4", "vbat_v", "x", "y", "z", "roll", "yaw", "vx", "vy",
            "vz"
        ]
    );
    // The physics of the flight: a 1-cell LiPo (3.0-4.2 V), and the estimate's vertical
    // velocity integrates to its height change, sign and size (the Kalman filter's position
    // and velocity need not integrate exactly: 0.549 m against 0.564 m measured, 2.7%; a
    // flipped or misscaled vz would be off by 200% or by its scale).
    let vbat = get("vbat_v");
    assert!(vbat.iter().all(|v| (3.0..=4.2).contains(v)), "battery");
    let (z, vz) = (get("z"), get("vz"));
    let top = z
        .iter()
        .enumerate()
        .fold(0, |m, (k, v)| if *v > z[m] { k } else { m });
    let climbed: f64 = (1..=top)
        .map(|k| 0.5 * (vz[k] + vz[k - 1]) * (t[k] - t[k - 1]))
        .sum();
    let rise = z[top] - z[0];
    assert!(
        rise > 0.5 && (climbed - rise).abs() < 0.05 * rise,
        "{climbed} vs {rise}"
    );
    // The CSV's header has t first, then the firmware's names.
    let (header, _) = read_csv(&out);
    assert_eq!(&header[..3], ["t", "motor.m1", "motor.m2"]);
    // The controller logs give the body rates from the PID's gyro copy, its pitch rate
    // negated back from the legacy sign.
    let c = dir.join("c.parquet");
    let o = flightlog_cmd(&[
        "import",
        crazypad()
            .join("controller_data/E8_log00")
            .to_str()
            .expect("utf-8"),
        "--format",
        "cfusd",
        "--out",
        c.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let c = FlightLog::read(&c).expect("parquet reads back");
    let q = c.column("q").expect("q");
    let r_pitch = c.column("controller.r_pitch").expect("r_pitch");
    assert!(q.iter().zip(r_pitch).all(|(q, p)| *q == -p));
}

#[test]
fn bad_imports_name_the_file_and_the_byte_and_write_nothing() {
    let dir = scratch("flightlog_refused");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let good = bytes("motor_data/E8_log00");
    let mut flipped = good.clone();
    flipped[1000] ^= 1;
    let cases: Vec<(&str, Vec<u8>, &[&str], &str)> = vec![
        ("empty", Vec::new(), &[], "0 bytes: too short for a uSD log"),
        ("flipped", flipped, &[], "the CRC-32 of bytes 0..229549"),
        (
            "cut",
            good[..good.len() - 50].to_vec(),
            &["--ignore-crc"],
            "the log ends inside a 'fixedFrequency' record",
        ),
        (
            "other",
            good.clone(),
            &["--event", "lhAngle"],
            "no event type 'lhAngle' has records; the log's: 'fixedFrequency' (2604 records)",
        ),
    ];
    for (name, content, extra, needle) in cases {
        let file = dir.join(name);
        std::fs::write(&file, content).expect("write");
        let out = dir.join(format!("out_{name}"));
        std::fs::create_dir_all(&out).expect("mkdir");
        let target = out.join("log.csv");
        let mut args = vec![
            "import",
            file.to_str().expect("utf-8"),
            "--format",
            "cfusd",
            "--out",
            target.to_str().expect("utf-8"),
        ];
        args.extend(extra);
        let o = flightlog_cmd(&args);
        let err = text(&o.stderr);
        assert!(!o.status.success(), "{name}");
        assert!(
            err.contains(file.to_str().expect("utf-8")) && err.contains(needle),
            "{name}: {err}"
        );
        assert!(files_in(&out).is_empty(), "{name}: nothing written");
    }
    // An output that is neither .csv nor .parquet.
    let o = flightlog_cmd(&[
        "import",
        crazypad()
            .join("motor_data/E8_log00")
            .to_str()
            .expect("utf-8"),
        "--format",
        "cfusd",
        "--out",
        dir.join("log.txt").to_str().expect("utf-8"),
    ]);
    assert!(
        !o.status.success()
            && text(&o.stderr).contains("a flight log is a .csv or a .parquet file")
    );
    assert!(!dir.join("log.txt").exists());
}

#[test]
fn tables_round_trip_and_bad_tables_are_refused_by_line() {
    let dir = scratch("flightlog_tables");
    std::fs::create_dir_all(&dir).expect("mkdir");
    // Every double survives CSV (shortest round-trip decimals) and Parquet bit for bit, a
    // missing value too.
    let log = FlightLog::new(
        vec![0.0, 0.01, 0.02],
        vec![
            Column {
                name: "x".into(),
                values: vec![0.1, f64::NAN, -1e-300],
            },
            Column {
                name: "motor.m1".into(),
                values: vec![65535.0, 1.0 / 3.0, 2.5e17],
            },
        ],
    )
    .expect("a log");
    for ext in ["csv", "parquet"] {
        let path = dir.join(format!("log.{ext}"));
        log.write(&path).expect("write");
        let back = FlightLog::read(&path).expect("read");
        assert_eq!(back.t_s(), log.t_s(), "{ext}");
        for (a, b) in back.columns().iter().zip(log.columns()) {
            assert_eq!(a.name, b.name);
            let bits = |v: &[f64]| {
                v.iter()
                    .map(|x| if x.is_nan() { u64::MAX } else { x.to_bits() })
                    .collect::<Vec<_>>()
            };
            assert_eq!(bits(&a.values), bits(&b.values), "{ext} {}", a.name);
        }
    }
    let refused = |name: &str, body: &str, needle: &str| {
        let path = dir.join(name);
        std::fs::write(&path, body).expect("write");
        let err = FlightLog::read(&path).expect_err(name).to_string();
        assert!(
            err.contains(path.to_str().expect("utf-8")) && err.contains(needle),
            "{name}: {err}"
        );
    };
    refused(
        "no_t.csv",
        "time,x\n0,1\n",
        "line 1: the first column must be t",
    );
    refused(
        "word.csv",
        "t,x\n0,1\n0.01,one\n",
        "line 3, column 'x': \"one\" is not a number",
    );
    refused(
        "back.csv",
        "t,x\n0,1\n0.02,1\n0.01,1\n",
        "t at row 3: 0.01 s does not come after 0.02 s",
    );
    refused("twice.csv", "t,x,x\n0,1,2\n", "column 'x' appears twice");
    refused("ragged.csv", "t,x\n0,1\n0.01\n", "line 3");
    refused("inf.csv", "t,x\n0,inf\n", "column 'x' at row 1: inf");
    refused(
        "log.json",
        "{}",
        "a flight log is a .csv or a .parquet file",
    );
    let e = FlightLog::new(
        vec![0.0],
        vec![Column {
            name: "t".into(),
            values: vec![1.0],
        }],
    );
    assert!(matches!(e, Err(TableError::Invalid(why)) if why.contains("'t' appears twice")));
}
