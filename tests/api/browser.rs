//! The home page in a real browser: headless Chromium loads `GET /` from the running server
//! with a query that fills the form and submits it (`form.requestSubmit()`, so the page's own
//! submit handler calls `POST /gait`), and the answer must appear in the DOM.
//!
//! `scripts/test.sh` installs Debian's `chromium` when `/usr/bin/chromium` is missing;
//! `CHROMIUM` names another binary.

use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use crate::helpers::Server;

/// The longest a page load may take, wall clock, before the browser is killed.
const BROWSER_TIMEOUT: Duration = Duration::from_secs(90);

fn chromium() -> String {
    let path = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".to_owned());
    assert!(
        std::path::Path::new(&path).exists(),
        "no browser at {path}: run scripts/test.sh (it installs Debian's chromium) or set CHROMIUM"
    );
    path
}

/// The DOM of `url` after its scripts ran (and the fetches they started finished), from
/// headless Chromium with a fresh profile; bounded by [`BROWSER_TIMEOUT`].
fn dump_dom(url: &str) -> String {
    static RUNS: AtomicUsize = AtomicUsize::new(0);
    let profile = std::env::temp_dir().join(format!(
        "compass-gait-chromium-{}-{}",
        std::process::id(),
        RUNS.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = std::fs::remove_dir_all(&profile);
    std::fs::create_dir_all(&profile).expect("profile dir");
    let out_path = profile.join("dom.html");
    let out = std::fs::File::create(&out_path).expect("dom file");
    let err_path = profile.join("stderr.txt");
    let err = std::fs::File::create(&err_path).expect("stderr file");
    let mut child = Command::new(chromium())
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--disable-dev-shm-usage",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--virtual-time-budget=10000")
        .arg("--dump-dom")
        .arg(url)
        .stdin(Stdio::null())
        .stdout(out)
        .stderr(err)
        .spawn()
        .expect("start chromium");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait for chromium") {
            break status;
        }
        if start.elapsed() > BROWSER_TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            let _ = std::fs::remove_dir_all(&profile);
            panic!("chromium did not finish loading {url} within {BROWSER_TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let dom = std::fs::read_to_string(&out_path).unwrap_or_default();
    let stderr = std::fs::read_to_string(&err_path).unwrap_or_default();
    let _ = std::fs::remove_dir_all(&profile);
    assert!(
        status.success(),
        "chromium exited with {status}: {}",
        stderr.lines().rev().take(10).collect::<Vec<_>>().join("\n")
    );
    dom
}

async fn page_dom(s: &Server, query: &str) -> String {
    let url = format!("{}/{query}", s.base);
    tokio::task::spawn_blocking(move || dump_dom(&url))
        .await
        .expect("browser task")
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_form_solves_a_gait_in_a_real_browser() {
    let s = Server::start().await;
    let dom = page_dom(&s, "?step_length=0.73&speed=0.41&submit").await;
    assert!(
        dom.contains(r#"id="result" data-status="ok""#),
        "no answer shown: {}",
        &dom[dom.find("id=\"result\"").unwrap_or(0)..][..300.min(dom.len())]
    );
    // The README's answer for this gait: P₀ and w₀ to every digit.
    assert!(dom.contains("0.20534798184572292"), "P₀ not shown");
    assert!(dom.contains("0.3692734287601749"), "w₀ not shown");
    // The four figures are inline.
    assert_eq!(dom.matches("<svg ").count(), 4);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_form_shows_why_a_gait_does_not_exist_in_a_real_browser() {
    let s = Server::start().await;
    let dom = page_dom(&s, "?half_angle=0.8&midstance_speed=0.9&submit").await;
    assert!(dom.contains(r#"data-status="problem""#), "no problem shown");
    assert!(
        dom.contains("takeoff_before_heel_strike"),
        "no reason shown"
    );
    assert!(dom.contains("The walker leaves the ground before heel-strike"));
    // The failed margins are marked.
    assert!(
        dom.contains(r#"class="failed" data-key="ground_force.before_heel_strike""#)
            || dom.contains(r#"data-key="ground_force.before_heel_strike" class="failed""#),
        "failed margin not marked"
    );
    // Invalid input: the pointer and the reason are shown.
    let dom = page_dom(&s, "?step_length=abc&speed=0.41&submit").await;
    assert!(dom.contains(r#"data-status="problem""#));
    assert!(dom.contains("/step_length"), "the pointer is not shown");
}
