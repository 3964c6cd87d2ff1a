//! Any CSV through a column map: units and frames converted, and a CSV without a map refused.

use crate::common::{flightlog_cmd, scratch, text};
use quadsim::flightlog::FlightLog;

#[test]
fn a_csv_log_imports_through_its_map_in_units_and_frames() {
    // A PX4-like CSV: time in µs, position in mm and velocity in NED, yaw in degrees
    // measured from north toward east, a text column. In quadsim's frames (a half turn about
    // x from NED) north stays x, east becomes -y, down becomes -z, and yaw turns the other
    // way: 10 mm down is z = -0.01 m, a 30° heading east of north is yaw = -30°.
    let dir = scratch("flightlog_csv");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let csv = dir.join("px4.csv");
    std::fs::write(
        &csv,
        "timestamp,pos_n,pos_e,pos_d,vel_d,heading,mode,thr\n1000000,1000,-200,10,0.5,30,POSCTL,40\n1010000,1001,-201,11,0.25,31,POSCTL,\n",
    )
    .expect("write");
    let map = dir.join("px4.toml");
    std::fs::write(
        &map,
        "[time]\ncolumn = \"timestamp\"\nunit = \"us\"\n[[column]]\nname = \"x\"\nfrom = \"pos_n\"\nunit = \"mm\"\nframe = \"ned\"\n[[column]]\nname = \"y\"\nfrom = \"pos_e\"\nunit = \"mm\"\nframe = \"ned\"\n[[column]]\nname = \"z\"\nfrom = \"pos_d\"\nunit = \"mm\"\nframe = \"ned\"\n[[column]]\nname = \"vz\"\nfrom = \"vel_d\"\nframe = \"ned\"\n[[column]]\nname = \"yaw\"\nfrom = \"heading\"\nunit = \"deg\"\nframe = \"ned\"\n[[column]]\nname = \"throttle1\"\nfrom = \"thr\"\nunit = \"percent\"\n",
    )
    .expect("write");
    let out = dir.join("px4.parquet");
    let o = flightlog_cmd(&[
        "import",
        csv.to_str().expect("utf-8"),
        "--format",
        "csv",
        "--map",
        map.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains("left out (not numbers, or a name a mapped column takes): mode")
    );
    let log = FlightLog::read(&out).expect("reads");
    assert_eq!(log.t_s(), [1.0, 1.01]);
    let get = |n: &str| log.column(n).unwrap_or_else(|| panic!("{n}")).to_vec();
    // Each is the field times its scale, to the last bit of that product.
    assert_eq!(get("x"), [1000.0 * 0.001, 1001.0 * 0.001]);
    assert_eq!(get("y"), [-200.0 * -0.001, -201.0 * -0.001]);
    assert_eq!(get("z"), [10.0 * -0.001, 11.0 * -0.001]);
    assert_eq!(get("vz"), [-0.5, -0.25]);
    let deg = std::f64::consts::PI / 180.0;
    assert_eq!(get("yaw"), [30.0 * -deg, 31.0 * -deg]);
    assert_eq!(get("throttle1")[0], 0.4);
    assert!(
        get("throttle1")[1].is_nan(),
        "an empty field is a missing value"
    );
    // The CSV's own columns are kept under their names, the text column left out.
    assert_eq!(get("pos_d"), [10.0, 11.0]);
    assert!(log.column("mode").is_none());
    // Bad maps and CSVs, each named with its key or line; nothing written.
    let refused = |name: &str, map_text: &str, csv_text: &str, needle: &str| {
        let (m, c) = (
            dir.join(format!("{name}.toml")),
            dir.join(format!("{name}.csv")),
        );
        std::fs::write(&m, map_text).expect("write");
        std::fs::write(&c, csv_text).expect("write");
        let target = dir.join(format!("{name}.out.csv"));
        let o = flightlog_cmd(&[
            "import",
            c.to_str().expect("utf-8"),
            "--format",
            "csv",
            "--map",
            m.to_str().expect("utf-8"),
            "--out",
            target.to_str().expect("utf-8"),
        ]);
        let err = text(&o.stderr);
        assert!(!o.status.success() && err.contains(needle), "{name}: {err}");
        assert!(!target.exists(), "{name}: nothing written");
    };
    let t = "[time]\ncolumn = \"t\"\n";
    refused(
        "name",
        &format!("{t}[[column]]\nname = \"height\"\nfrom = \"h\"\n"),
        "t,h\n0,1\n",
        "column[1].name: 'height' is not a standard column",
    );
    refused(
        "unit",
        &format!("{t}[[column]]\nname = \"z\"\nfrom = \"h\"\nunit = \"ft\"\n"),
        "t,h\n0,1\n",
        "column[1].unit: unit \"ft\" is not one of a length's: m, cm, mm",
    );
    refused(
        "frame",
        &format!("{t}[[column]]\nname = \"z\"\nfrom = \"h\"\nframe = \"enu\"\n"),
        "t,h\n0,1\n",
        "column[1].frame: \"enu\" is not",
    );
    refused(
        "tunit",
        "[time]\ncolumn = \"t\"\nunit = \"min\"\n",
        "t,h\n0,1\n",
        "time.unit: \"min\"",
    );
    refused(
        "missing",
        &format!("{t}[[column]]\nname = \"z\"\nfrom = \"alt\"\n"),
        "t,h\n0,1\n",
        "line 1: no column 'alt' (the map's column[1].from); the CSV's: t, h",
    );
    refused(
        "word",
        &format!("{t}[[column]]\nname = \"z\"\nfrom = \"h\"\n"),
        "t,h\n0,1\n0.1,high\n",
        "line 3, column 'h': \"high\" is not a number",
    );
    refused(
        "typo",
        "[time]\ncolumn = \"t\"\nunits = \"s\"\n",
        "t,h\n0,1\n",
        "unknown field `units`",
    );
    refused(
        "twice",
        &format!(
            "{t}[[column]]\nname = \"z\"\nfrom = \"h\"\n[[column]]\nname = \"z\"\nfrom = \"t\"\n"
        ),
        "t,h\n0,1\n",
        "column[2].name: 'z' is mapped twice",
    );
    let o = flightlog_cmd(&[
        "import",
        csv.to_str().expect("utf-8"),
        "--format",
        "csv",
        "--out",
        dir.join("x.csv").to_str().expect("utf-8"),
    ]);
    assert!(!o.status.success() && text(&o.stderr).contains("--format csv needs --map MAP.toml"));
}
