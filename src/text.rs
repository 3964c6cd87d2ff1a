//! Text shared by messages and outputs: numbers as short decimals, control characters made
//! visible, and the one bounded reader of the text files a user gives.

/// The largest text file quadsim reads (a scenario, sweep, URDF, column map or shard
/// record), bytes: such files are a few kB; a larger one is refused before it is read whole.
pub const MAX_TEXT_FILE_BYTES: u64 = 16 << 20;

/// Reads the text file at `path` whole, refusing one larger than [`MAX_TEXT_FILE_BYTES`]
/// (an [`std::io::ErrorKind::InvalidData`] error that says so) without reading past it.
pub fn read_text_file(path: &std::path::Path) -> std::io::Result<String> {
    use std::io::Read;
    let mut text = String::new();
    std::fs::File::open(path)?
        .take(MAX_TEXT_FILE_BYTES + 1)
        .read_to_string(&mut text)?;
    if text.len() as u64 > MAX_TEXT_FILE_BYTES {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "larger than {} MiB, which no scenario, sweep, URDF or column map needs",
                MAX_TEXT_FILE_BYTES >> 20
            ),
        ));
    }
    Ok(text)
}

/// A number as the shortest decimal that reads back to the same `f64`: `10`, `0.367875`,
/// `-0.5`; exponent notation only outside [1e-5, 1e16) (`1e-7`, `2.5e20`), and `0` for -0.
pub fn format_number(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if (1e-5..1e16).contains(&a) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `text` with every control character written as its Rust escape (`\u{7}`), so that it can
/// go into XML (SVG), Markdown or a terminal without breaking them.
pub fn escape_controls(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// An error type that carries a message from below (a plotters, Parquet or parser message)
/// under its own name: the struct, its `Display` (the message) and `From<String>` and
/// `From<&str>`, so `?` lifts a `Result<_, String>` into it.
macro_rules! message_error {
    ($(#[$meta:meta])* $name:ident) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, thiserror::Error)]
        #[error("{0}")]
        pub struct $name(String);

        impl From<String> for $name {
            fn from(message: String) -> Self {
                Self(message)
            }
        }

        impl From<&str> for $name {
            fn from(message: &str) -> Self {
                Self(message.to_string())
            }
        }
    };
}
pub(crate) use message_error;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_exact() {
        for (x, s) in [
            (10.0, "10"),
            (0.367875, "0.367875"),
            (-0.0, "0"),
            (1e-7, "1e-7"),
            (2.5e20, "2.5e20"),
            (-3.25, "-3.25"),
        ] {
            assert_eq!(format_number(x), s);
        }
        // Round trip: every printed number reads back to the same bits.
        for x in [
            0.1 + 0.2,
            1.0 / 3.0,
            9.81e-300,
            6.02e23,
            f64::MAX,
            f64::MIN_POSITIVE,
        ] {
            assert_eq!(format_number(x).parse::<f64>().ok(), Some(x), "{x}");
        }
    }

    #[test]
    fn control_characters_become_visible() {
        assert_eq!(escape_controls("a\u{7}b\u{1b}[31m"), "a\\u{7}b\\u{1b}[31m");
        assert_eq!(escape_controls("plain <b> & é"), "plain <b> & é");
    }
}
