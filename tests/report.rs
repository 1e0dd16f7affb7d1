//! `vigil report`: a self-contained HTML page, loaded in a real browser (headless Chromium):
//! no script errors or console messages, the slider moves the intruder and the guards, and a
//! screenshot is not blank.
//!
//! Chromium is found as `$VIGIL_CHROMIUM`, else `chromium` on the PATH. `.ci/run` installs it
//! and sets `VIGIL_REQUIRE_BROWSER=1`, so in CI a missing browser fails the test; elsewhere
//! (a fresh machine running the README's test command) the browser checks are skipped with a
//! message, and the page's own checks still run.
mod common;
use common::vigil;
use std::path::{Path, PathBuf};
use std::process::Command;

const HEXAGON: &str = r#"{"format": "vigil-scene/1",
 "polygon": [["0","0"],["1","-3"],["5","-3"],["5","0"],["4","3"],["0","3"]],
 "triangulation": [[0,3],[0,4],[1,3]],
 "guards": [[0,3]], "intruder": ["1/10", "29/10"]}"#;

fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("VIGIL_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("chromium"))
        .find(|p| p.is_file())
}

/// Headless Chromium with the flags this machine's closed network needs, and a fresh profile.
fn browser(exe: &Path, profile: &Path) -> Command {
    let mut c = Command::new(exe);
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--enable-logging=stderr",
        "--v=0",
    ])
    .arg(format!("--user-data-dir={}", profile.display()));
    c
}

fn report(dir: &Path, args: &[&str], name: &str) -> (PathBuf, String) {
    let out = dir.join(name);
    let mut a: Vec<&str> = vec!["report"];
    a.extend_from_slice(args);
    let o = out.to_str().unwrap().to_string();
    a.extend_from_slice(&["-o", &o, "--frames", "60"]);
    let (code, _, err) = vigil(&a);
    assert!(code == 0 || code == 1, "{args:?}: {err}");
    let html = std::fs::read_to_string(&out).unwrap();
    (out, html)
}

/// The page fetches nothing: no external scripts, styles, images or links (the SVG namespace
/// URI is a name, not a request).
fn self_contained(html: &str) {
    let stripped = html.replace("http://www.w3.org/2000/svg", "");
    for bad in ["http://", "https://", "src=", "href=", "@import", "url("] {
        assert!(
            !stripped.contains(bad),
            "the page refers outside itself: {bad}"
        );
    }
}

#[test]
fn report_pages_load_animate_and_draw_in_a_browser() {
    let dir = std::env::temp_dir().join(format!("vigil-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let hex = dir.join("hexagon.json");
    std::fs::write(&hex, HEXAGON).unwrap();
    let h = hex.to_str().unwrap();
    // ESCAPES (the counterexample animated, the guard moves) and TRACKED (an adversary).
    let (escapes, html_e) = report(&dir, &[h, "--ratio", "1"], "escapes.html");
    assert!(html_e.contains("<b>escapes</b>"));
    assert!(html_e.contains("coverage lost at t ="));
    assert!(html_e.contains("r_max ∈ [3/5,"), "the bracket is reported");
    let (tracked, html_t) = report(&dir, &["--ratio", "1/4"], "tracked.html");
    assert!(html_t.contains("<b>tracked</b>"));
    assert!(html_t.contains("adversary random:1:6"));
    // Two intruders (issue 21): both drawn and animated, the law for two.
    let hub =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/intruders/hub.json");
    let hub = hub.to_str().unwrap();
    let (_, html_2e) = report(
        &dir,
        &[hub, "--ratio", "1/2", "--intruders", "2"],
        "two-escapes.html",
    );
    assert!(html_2e.contains("<b>escapes</b> with 2 intruders"));
    assert!(html_2e.contains("intruder 1: coverage lost at t ="));
    assert_eq!(
        html_2e.matches("stroke-dasharray").count(),
        2,
        "both paths drawn"
    );
    let (two, html_2t) = report(
        &dir,
        &[hub, "--ratio", "1/4", "--intruders", "2"],
        "two-tracked.html",
    );
    assert!(html_2t.contains("<b>tracked</b> with 2 intruders"));
    for html in [&html_e, &html_t, &html_2e, &html_2t] {
        self_contained(html);
        assert!(html.contains(r#"id="slider""#) && html.contains(r#"id="intruder""#));
    }
    for html in [&html_2e, &html_2t] {
        assert!(
            html.contains(r#"id="intruder1""#),
            "the second intruder is drawn"
        );
        assert!(html.contains(r#""qc":["#), "its coverage is in every frame");
    }
    let Some(exe) = chromium() else {
        assert!(
            std::env::var_os("VIGIL_REQUIRE_BROWSER").is_none(),
            "VIGIL_REQUIRE_BROWSER is set but no chromium was found"
        );
        println!("no chromium: browser checks skipped (.ci/run installs it)");
        return;
    };
    for (page, guards_move) in [(&escapes, true), (&tracked, false), (&two, false)] {
        let profile = dir.join(format!(
            "profile-{}",
            page.file_stem().unwrap().to_str().unwrap()
        ));
        let url = format!("file://{}#selftest", page.display());
        let out = browser(&exe, &profile)
            .arg("--dump-dom")
            .arg(&url)
            .output()
            .expect("run chromium");
        let dom = String::from_utf8_lossy(&out.stdout);
        let log = String::from_utf8_lossy(&out.stderr);
        let line = dom
            .lines()
            .find(|l| l.contains("selftest: "))
            .unwrap_or_else(|| panic!("no self-test result in the DOM of {url}; stderr:\n{log}"));
        assert!(line.contains("selftest: ok"), "{line}");
        assert!(line.contains("intruder_moved=true"), "{line}");
        if guards_move {
            assert!(line.contains("guards_moved=true"), "{line}");
        }
        for l in log.lines() {
            assert!(
                !l.contains("CONSOLE") && !l.contains("Uncaught"),
                "console output from {url}: {l}"
            );
        }
        // A screenshot that is not blank: many colours, a good share of non-white pixels.
        let shot = dir.join(format!(
            "{}.png",
            page.file_stem().unwrap().to_str().unwrap()
        ));
        let status = browser(&exe, &profile)
            .arg(format!("--screenshot={}", shot.display()))
            .arg("--window-size=1000,900")
            .arg(format!("file://{}", page.display()))
            .output()
            .expect("run chromium");
        assert!(
            shot.is_file(),
            "no screenshot: {}",
            String::from_utf8_lossy(&status.stderr)
        );
        let decoder =
            png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&shot).unwrap()));
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        let px = info.color_type.samples();
        let pixels: Vec<&[u8]> = buf[..info.buffer_size()].chunks(px).collect();
        let distinct: std::collections::BTreeSet<&[u8]> = pixels.iter().copied().collect();
        let coloured = pixels
            .iter()
            .filter(|p| p.iter().take(3).any(|&c| c < 200))
            .count();
        assert!(distinct.len() > 50, "{} colours only", distinct.len());
        assert!(
            coloured * 20 > pixels.len(),
            "mostly blank: {coloured} of {}",
            pixels.len()
        );
    }
}

/// `report --json` writes the same page and prints a summary whose verdict agrees with
/// `certify` on the same scene; having written the page it exits 0 whatever the verdict.
#[test]
fn report_json_summary_agrees_with_certify() {
    let dir = std::env::temp_dir().join(format!("vigil-report-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for r in ["1/2", "2"] {
        let out = dir.join(format!("r{}.html", r.replace('/', "_")));
        let out_s = out.to_str().unwrap();
        let (code, stdout, err) =
            vigil(&["report", "--ratio", r, "--no-rmax", "--json", "-o", out_s]);
        let v: serde_json::Value =
            serde_json::from_str(stdout.trim()).unwrap_or_else(|e| panic!("{e}: {stdout} {err}"));
        let (ccode, cout, _) = vigil(&["certify", "--ratio", r, "--json"]);
        let c: serde_json::Value = serde_json::from_str(cout.trim()).unwrap();
        assert_eq!(code, 0, "r = {r}: the page was written");
        assert_eq!(
            ccode,
            if c["verdict"] == "tracked" { 0 } else { 1 },
            "r = {r}"
        );
        assert_eq!(v["verdict"], c["verdict"], "r = {r}");
        assert_eq!(v["ratio"], r);
        assert!(v.get("rmax").is_none(), "--no-rmax: {v}");
        assert_eq!(v["output"], out_s);
        self_contained(&std::fs::read_to_string(&out).unwrap());
    }
    std::fs::remove_dir_all(&dir).ok();
}
