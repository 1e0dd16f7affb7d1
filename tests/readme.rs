//! The README's workflow runs as written: every `vigil …` line of its "workflow" section, in
//! order, in a scratch folder (the repository's files reached by absolute path), with
//! the exit statuses and verdicts the README states.

#[test]
fn the_readme_workflow_runs_as_written() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let section = readme
        .split("## The workflow on a floor plan")
        .nth(1)
        .expect("a workflow section")
        .split("\n## ")
        .next()
        .unwrap();
    let commands: Vec<Vec<String>> = section
        .lines()
        .filter(|l| l.starts_with("vigil "))
        .map(|l| {
            let l = l.split(" #").next().unwrap().trim();
            l.split_whitespace()
                .skip(1)
                .map(|w| {
                    if w.starts_with("examples/") || w.starts_with("tests/data/") {
                        root.join(w).display().to_string()
                    } else {
                        w.to_string()
                    }
                })
                .collect()
        })
        .collect();
    let verbs: Vec<&str> = commands.iter().map(|c| c[0].as_str()).collect();
    assert_eq!(
        verbs,
        ["certify", "plan", "certify", "rmax", "report"],
        "{section}"
    );
    let dir = std::env::temp_dir().join(format!("vigil-readme-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = |args: &[String]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_vigil"))
            .args(args)
            .current_dir(&dir)
            .output()
            .unwrap();
        (
            out.status.code().unwrap_or(-1),
            String::from_utf8_lossy(&out.stdout).into_owned(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    // The default deployment escapes; the plan, its certificate, r_max and the report succeed.
    let (code, out, err) = run(&commands[0]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(out.starts_with("ESCAPES"), "{out}");
    let (code, out, err) = run(&commands[1]);
    assert_eq!(code, 0, "{err}");
    let guards = out
        .lines()
        .find_map(|l| l.strip_prefix("--guards "))
        .expect("plan prints its guards in --guards syntax");
    assert!(dir.join("planned.json").exists());
    let (code, out, err) = run(&commands[2]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("TRACKED: r = 1/8"), "{out}");
    // The printed --guards line certifies the same way on the original floor plan.
    let mut again = commands[0].clone();
    again.extend(["--guards".to_string(), guards.to_string()]);
    let (code, out, _) = run(&again);
    assert_eq!(code, 0, "{out}");
    let (code, out, err) = run(&commands[3]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("r_max in ["), "{out}");
    let (code, _, err) = run(&commands[4]);
    assert_eq!(code, 0, "{err}");
    assert!(dir.join("report.html").exists());
    std::fs::remove_dir_all(&dir).ok();
}
