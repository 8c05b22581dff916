//! `harness sim show|bench` as researchers and our checks use them.

use std::path::PathBuf;
use std::process::Output;

mod common;

use common::{harness, scratch_path, stderr, stdout};

/// A fresh file path in this test crate's own scratch directory.
fn temp_file(name: &str) -> PathBuf {
    scratch_path("sim_cli", name)
}

fn show(world: &str, out: &std::path::Path) -> Output {
    harness(&[
        "sim",
        "show",
        "--world",
        world,
        "--out",
        out.to_str().unwrap(),
    ])
}

#[test]
fn show_draws_a_world_as_png() {
    let path = temp_file("t1.png");
    let out = show("t1", &path);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stdout(&out).contains("wrote"), "{}", stdout(&out));
    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "a PNG signature");
    // IHDR: width and height, big-endian, right after the signature and chunk header.
    let width = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let height = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    assert!(
        (300..=4000).contains(&width) && (300..=4000).contains(&height),
        "{width} x {height}"
    );
    assert!(
        bytes.len() > 5_000,
        "{} bytes: an empty picture?",
        bytes.len()
    );
}

#[test]
fn show_draws_a_world_as_svg() {
    let path = temp_file("t3.svg");
    let out = show("t3", &path);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("<svg"), "{}", &text[..text.len().min(200)]);
    assert!(text.contains("t3"), "the title names the world");
    assert!(text.matches("<line").count() + text.matches("<polyline").count() > 10);
}

#[test]
fn show_refuses_an_unknown_world_and_a_bad_extension() {
    let path = temp_file("nowhere.png");
    let out = show("t9", &path);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("unknown world \"t9\""),
        "{}",
        stderr(&out)
    );
    assert!(!path.exists());

    let path = temp_file("t1.jpg");
    let out = show("t1", &path);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains(".png or .svg") && stderr(&out).contains("t1.jpg"),
        "{}",
        stderr(&out)
    );
}

/// The numbers of the benchmark's last line,
/// `sim_seconds=<s> wall_seconds=<w> real_time_factor=<r>`.
fn last_line_figures(out: &Output) -> [f64; 3] {
    assert!(out.status.success(), "{}", stderr(out));
    let text = stdout(out);
    let last = text.lines().last().expect("some output");
    let fields: Vec<&str> = last.split(' ').collect();
    let keys = ["sim_seconds", "wall_seconds", "real_time_factor"];
    assert_eq!(fields.len(), 3, "{last}");
    let mut figures = [0.0f64; 3];
    for ((field, key), figure) in fields.iter().zip(keys).zip(&mut figures) {
        let (k, v) = field.split_once('=').unwrap_or_else(|| panic!("{last}"));
        assert_eq!(k, key, "{last}");
        *figure = v.parse().unwrap_or_else(|e| panic!("{v}: {e}"));
        assert!(*figure > 0.0 && figure.is_finite(), "{last}");
    }
    figures
}

/// Runs `harness sim bench --world t1 --seconds 5` with `extra` arguments, checks its last
/// line (`sim_seconds` about 5, the factor their ratio) and returns the output.
fn bench_t1_5s(extra: &[&str]) -> Output {
    let mut args = vec!["sim", "bench", "--world", "t1", "--seconds", "5"];
    args.extend(extra);
    let out = harness(&args);
    let [s, w, r] = last_line_figures(&out);
    assert!((s - 5.0).abs() < 0.051, "{s}");
    // wall_seconds is printed to 0.1 ms, the factor to 0.1.
    let (low, high) = (s / (w + 5e-5) - 0.05, s / (w - 5e-5).max(1e-9) + 0.05);
    assert!(low <= r && r <= high, "{r} vs {s} / {w}");
    out
}

#[test]
fn bench_prints_the_real_time_factor_as_its_last_line() {
    let out = bench_t1_5s(&["--repeat", "1"]);
    assert_eq!(stdout(&out).lines().count(), 1, "{}", stdout(&out));
}

#[test]
fn bench_with_recording_also_prints_the_overhead() {
    let out = bench_t1_5s(&["--record"]);
    let text = stdout(&out);
    let recording = text
        .lines()
        .find(|l| l.starts_with("recording: "))
        .unwrap_or_else(|| panic!("{text}"));
    let bytes: usize = recording
        .split(' ')
        .find_map(|f| f.strip_prefix("bytes="))
        .unwrap_or_else(|| panic!("{recording}"))
        .parse()
        .unwrap();
    // 5 s of a 360-beam laser at 10 Hz alone is over 50 kB of JSON.
    assert!(bytes > 50_000, "{recording}");
    assert!(recording.contains("overhead_percent="), "{recording}");
}

#[test]
fn bench_refuses_a_non_positive_duration() {
    let out = harness(&["sim", "bench", "--world", "t1", "--seconds", "0"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--seconds"), "{}", stderr(&out));
}
