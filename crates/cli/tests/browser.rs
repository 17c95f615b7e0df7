//! `report.html` and `replay.html` from a fresh `reproduce` run, opened in real headless
//! Chromium through chromedriver (W3C WebDriver over HTTP, with a small blocking client on
//! `std::net`).
//!
//! Without chromedriver the test fails when `CI` is set, and otherwise prints why it is
//! skipped and passes (install Debian's `chromium` and `chromium-driver` to run it).
//! Screenshots are kept under `target/browser-test/`.

use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

fn find(names: &[&str]) -> Option<PathBuf> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    for name in names {
        for dir in std::env::split_paths(&path).chain([PathBuf::from("/usr/bin")]) {
            let p = dir.join(name);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// The chromedriver process, ended (by its own handle) when dropped.
struct Driver {
    child: Child,
    port: u16,
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn decode_chunked(mut b: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    while let Some(i) = b.windows(2).position(|w| w == b"\r\n") {
        let size = usize::from_str_radix(
            std::str::from_utf8(&b[..i])
                .unwrap()
                .split(';')
                .next()
                .unwrap()
                .trim(),
            16,
        )
        .unwrap();
        if size == 0 {
            break;
        }
        out.extend_from_slice(&b[i + 2..i + 2 + size]);
        b = &b[i + 2 + size + 2..];
    }
    out
}

impl Driver {
    /// One WebDriver command; returns the response's `value`, or the error's message.
    fn call(&self, method: &str, path: &str, body: Option<Value>) -> Result<Value, String> {
        let mut s = TcpStream::connect(("127.0.0.1", self.port)).map_err(|e| e.to_string())?;
        s.set_read_timeout(Some(Duration::from_secs(120))).unwrap();
        let body = body.map(|b| b.to_string()).unwrap_or_default();
        write!(
            s,
            "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{}\r\nContent-Type: application/json; charset=utf-8\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
            self.port,
            body.len()
        )
        .map_err(|e| e.to_string())?;
        // chromedriver keeps the connection alive: read the header, then exactly the body.
        let mut resp = Vec::new();
        let mut buf = [0u8; 65536];
        let split = loop {
            if let Some(i) = resp.windows(4).position(|w| w == b"\r\n\r\n") {
                break i;
            }
            let k = s.read(&mut buf).map_err(|e| e.to_string())?;
            if k == 0 {
                return Err("connection closed before the header ended".into());
            }
            resp.extend_from_slice(&buf[..k]);
        };
        let head = String::from_utf8_lossy(&resp[..split]).to_lowercase();
        let chunked = head.contains("transfer-encoding: chunked")
            || head.contains("transfer-encoding:chunked");
        let length: Option<usize> = head
            .lines()
            .find_map(|l| l.strip_prefix("content-length:"))
            .and_then(|v| v.trim().parse().ok());
        let mut raw = resp[split + 4..].to_vec();
        loop {
            let done = match (chunked, length) {
                (true, _) => raw.ends_with(b"0\r\n\r\n"),
                (false, Some(n)) => raw.len() >= n,
                (false, None) => false,
            };
            if done {
                break;
            }
            let k = s.read(&mut buf).map_err(|e| e.to_string())?;
            if k == 0 {
                break;
            }
            raw.extend_from_slice(&buf[..k]);
        }
        let payload = if chunked { decode_chunked(&raw) } else { raw };
        let status: u16 = head
            .split_whitespace()
            .nth(1)
            .and_then(|c| c.parse().ok())
            .unwrap_or(0);
        let v: Value = serde_json::from_slice(&payload)
            .map_err(|e| format!("{e}: {}", String::from_utf8_lossy(&payload)))?;
        if status != 200 {
            return Err(format!("{method} {path}: HTTP {status}: {}", v["value"]));
        }
        Ok(v["value"].clone())
    }
}

struct Session<'a> {
    d: &'a Driver,
    id: String,
}

const ELEMENT: &str = "element-6066-11e4-a52e-4f735466cecf";

impl Session<'_> {
    fn cmd(&self, method: &str, what: &str, body: Option<Value>) -> Value {
        let path = format!("/session/{}{what}", self.id);
        self.d
            .call(method, &path, body)
            .unwrap_or_else(|e| panic!("{e}"))
    }
    fn open(&self, file: &Path) {
        let url = format!("file://{}", file.display());
        self.cmd("POST", "/url", Some(json!({ "url": url })));
    }
    fn js(&self, script: &str) -> Value {
        self.cmd(
            "POST",
            "/execute/sync",
            Some(json!({ "script": script, "args": [] })),
        )
    }
    fn element(&self, css: &str) -> String {
        let v = self.cmd(
            "POST",
            "/element",
            Some(json!({ "using": "css selector", "value": css })),
        );
        v[ELEMENT]
            .as_str()
            .unwrap_or_else(|| panic!("{css}: {v}"))
            .to_string()
    }
    fn click(&self, css: &str) {
        let e = self.element(css);
        self.cmd("POST", &format!("/element/{e}/click"), Some(json!({})));
    }
    /// Presses and releases one key (a WebDriver key code such as "\u{E014}").
    fn key(&self, key: &str) {
        self.cmd(
            "POST",
            "/actions",
            Some(
                json!({ "actions": [{ "type": "key", "id": "keyboard", "actions": [
                    { "type": "keyDown", "value": key }, { "type": "keyUp", "value": key }
                ]}]}),
            ),
        );
        self.cmd("DELETE", "/actions", None);
    }
    fn moves(&self) -> i64 {
        let v = self.js("return document.getElementById('arena').dataset.move;");
        let canvas: i64 = v.as_str().unwrap().parse().unwrap();
        let body: i64 = self
            .js("return document.body.dataset.move;")
            .as_str()
            .unwrap()
            .parse()
            .unwrap();
        assert_eq!(canvas, body, "canvas and body disagree on data-move");
        canvas
    }
    /// Browser-log entries at level SEVERE (console errors, uncaught exceptions, failed
    /// loads).
    fn errors(&self) -> Vec<String> {
        let v = self
            .d
            .call(
                "POST",
                &format!("/session/{}/se/log", self.id),
                Some(json!({ "type": "browser" })),
            )
            .unwrap_or_else(|e| panic!("cannot read the browser log: {e}"));
        v.as_array()
            .unwrap()
            .iter()
            .filter(|e| e["level"] == "SEVERE")
            .map(|e| e["message"].as_str().unwrap_or("").to_string())
            .collect()
    }
    fn screenshot(&self, css: Option<&str>, to: &Path) -> Vec<u8> {
        let v = match css {
            Some(c) => {
                let e = self.element(c);
                self.cmd("GET", &format!("/element/{e}/screenshot"), None)
            }
            None => self.cmd("GET", "/screenshot", None),
        };
        let png = base64_decode(v.as_str().unwrap());
        assert_eq!(&png[1..4], b"PNG");
        std::fs::write(to, &png).unwrap();
        png
    }
}

fn base64_decode(s: &str) -> Vec<u8> {
    let val = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("bad base64"),
    };
    let bytes: Vec<u8> = s.bytes().filter(|c| !c.is_ascii_whitespace()).collect();
    let mut out = Vec::with_capacity(bytes.len() * 3 / 4);
    for chunk in bytes.chunks(4) {
        let pad = chunk.iter().filter(|&&c| c == b'=').count();
        let mut n = 0u32;
        for &c in chunk {
            n = n << 6 | if c == b'=' { 0 } else { val(c) as u32 };
        }
        let b = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        out.extend_from_slice(&b[..3 - pad]);
    }
    out
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

fn wait_until(what: &str, secs: u64, mut f: impl FnMut() -> bool) {
    let t = Instant::now();
    while !f() {
        assert!(
            t.elapsed() < Duration::from_secs(secs),
            "timed out waiting for {what}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn report_and_replay_work_in_headless_chromium() {
    let (Some(driver_bin), Some(chromium)) = (
        find(&["chromedriver"]),
        find(&["chromium", "chromium-browser", "google-chrome"]),
    ) else {
        if std::env::var_os("CI").is_some() {
            panic!(
                "CI is set but chromedriver or chromium is not installed (apt-get install chromium chromium-driver)"
            );
        }
        let why = "browser test (crates/cli/tests/browser.rs): chromedriver or chromium not found \
                   (install Debian's chromium and chromium-driver to run it)";
        eprintln!("SKIPPED {why}");
        // libtest hides what a passing test prints: scripts/test.sh names the skip at its end.
        if let Some(log) = std::env::var_os("ENTROBOT_SKIP_LOG") {
            use std::io::Write;
            if let Ok(mut f) = std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(log)
            {
                let _ = writeln!(f, "{why}");
            }
        }
        return;
    };

    let artefacts = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .unwrap()
        .join("browser-test");
    std::fs::create_dir_all(&artefacts).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let results = tmp.path().join("results");
    let out = Command::new(env!("CARGO_BIN_EXE_entrobot"))
        .args(["reproduce", "--out"])
        .arg(&results)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    // A long learning trial for the replay's smoothness.
    let big = tmp.path().join("big");
    std::fs::write(
        tmp.path().join("big.toml"),
        "[learning]\nmoves = 100000\n[evaluation]\nruns = 2\n",
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_entrobot"))
        .args(["reproduce", "--config"])
        .arg(tmp.path().join("big.toml"))
        .arg("--out")
        .arg(&big)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let size = std::fs::metadata(big.join("replay.html")).unwrap().len();
    assert!(
        size < 5_000_000,
        "replay.html of 100 000 moves is {size} bytes"
    );

    let port = free_port();
    let child = Command::new(&driver_bin)
        .arg(format!("--port={port}"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("chromedriver starts");
    let d = Driver { child, port };
    wait_until("chromedriver", 30, || {
        d.call("GET", "/status", None)
            .is_ok_and(|v| v["ready"] == true)
    });
    let profile = tmp.path().join("profile");
    let caps = json!({ "capabilities": { "alwaysMatch": {
        "browserName": "chrome",
        "goog:loggingPrefs": { "browser": "ALL" },
        "goog:chromeOptions": {
            "binary": chromium.display().to_string(),
            "args": [
                "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                "--no-first-run", "--disable-background-networking",
                "--disable-component-update", "--disable-sync",
                "--window-size=1400,1100",
                format!("--user-data-dir={}", profile.display()),
            ],
        },
    }}});
    let v = d
        .call("POST", "/session", Some(caps))
        .unwrap_or_else(|e| panic!("cannot start Chromium: {e}"));
    let s = Session {
        d: &d,
        id: v["sessionId"].as_str().unwrap().to_string(),
    };
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        check_report(&s, &results, &artefacts);
        check_replay(&s, &results, &artefacts);
        check_long_replay(&s, &big, &artefacts);
    }));
    let _ = d.call("DELETE", &format!("/session/{}", s.id), None);
    if let Err(p) = result {
        std::panic::resume_unwind(p);
    }
}

fn check_report(s: &Session, results: &Path, artefacts: &Path) {
    s.open(&results.join("report.html"));
    let v = s.js(
        "return { figures: document.querySelectorAll('figure').length, \
                  svgs: document.querySelectorAll('figure > svg').length, \
                  captions: [...document.querySelectorAll('figure figcaption')].filter(c => c.textContent.length > 40).length, \
                  sized: [...document.querySelectorAll('figure > svg')].filter(e => e.getBoundingClientRect().width > 200 && e.getBoundingClientRect().height > 150).length, \
                  ids: [...document.querySelectorAll('figure')].map(f => f.id), \
                  findings: document.querySelectorAll('#findings tbody tr').length, \
                  t1: document.querySelectorAll('#table1 tbody tr').length, \
                  paper: document.querySelectorAll('#paper-table1 tbody tr').length, \
                  scripts: document.scripts.length };",
    );
    assert_eq!(v["figures"], 6, "{v}");
    assert_eq!(v["svgs"], 6, "{v}");
    assert_eq!(v["captions"], 6, "{v}");
    assert_eq!(
        v["sized"], 6,
        "every figure is laid out at a visible size: {v}"
    );
    for id in [
        "fig-arena",
        "fig-states",
        "fig-entropy",
        "fig-reward-entropy",
        "fig-total-reward",
        "fig-predicted",
    ] {
        assert!(
            v["ids"].as_array().unwrap().iter().any(|x| x == id),
            "{id}: {v}"
        );
    }
    assert_eq!(v["findings"], 7, "{v}");
    assert_eq!(v["t1"], 9, "{v}");
    assert_eq!(v["paper"], 8, "{v}");
    assert_eq!(v["scripts"], 0, "{v}");
    // Table 1 and the paper's side by side, as the text says ("Left … Right").
    let t = s.js(
        "const a = document.getElementById('table1').parentElement.getBoundingClientRect(); \
         const b = document.getElementById('paper-table1').parentElement.getBoundingClientRect(); \
         return { at: a.top, bt: b.top, ar: a.right, bl: b.left, page: document.documentElement.scrollWidth, win: document.documentElement.clientWidth };",
    );
    assert_eq!(
        t["at"], t["bt"],
        "the two Table 1s do not sit side by side: {t}"
    );
    assert!(t["bl"].as_f64() >= t["ar"].as_f64(), "{t}");
    assert!(
        t["page"].as_f64() <= t["win"].as_f64(),
        "report.html scrolls sideways: {t}"
    );
    // The measures table scrolls in its own box, and names "policy" once.
    let m = s.js(
        "const w = document.getElementById('measures').parentElement; \
         return { overflow: getComputedStyle(w).overflowX, \
                  policy: [...document.querySelectorAll('#measures thead th')].filter(h => h.textContent.trim() === 'policy').length, \
                  fits: w.getBoundingClientRect().right <= document.documentElement.clientWidth };",
    );
    assert_eq!(m["overflow"], "auto", "{m}");
    assert_eq!(m["policy"], 1, "{m}");
    assert_eq!(m["fits"], true, "{m}");
    let errors = s.errors();
    assert!(
        errors.is_empty(),
        "console errors in report.html: {errors:?}"
    );
    s.screenshot(None, &artefacts.join("report.png"));
}

fn check_replay(s: &Session, results: &Path, artefacts: &Path) {
    s.open(&results.join("replay.html"));
    wait_until("the replay script", 20, || {
        s.js("return document.body.dataset.ready || '';") == "1"
    });
    let n = s.js("return JSON.parse(document.getElementById('meta').textContent).n;");
    assert_eq!(n, 502);
    assert_eq!(s.moves(), 0);
    let blank_check = "const c = document.getElementById('arena'); \
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; \
        const seen = new Set(); for (let i = 0; i < d.length; i += 4 * 7) seen.add(d[i] << 16 | d[i+1] << 8 | d[i+2]); \
        return seen.size;";
    let colours = s.js(blank_check).as_u64().unwrap();
    assert!(colours >= 4, "the canvas looks blank: {colours} colours");
    let shot0 = s.screenshot(Some("#arena"), &artefacts.join("replay-move-0.png"));
    let data0 = s.js("return document.getElementById('arena').toDataURL();");

    // The legend says what a filled sensor means; no move has a result yet.
    let legend = s.js("return document.getElementById('legend').textContent;");
    assert!(
        legend.as_str().unwrap().contains("sensor on dark floor"),
        "{legend}"
    );
    let result = s.js("return document.getElementById('result').textContent;");
    assert!(result.as_str().unwrap().starts_with('—'), "{result}");

    // Step forward and back with the buttons.
    s.click("#fwd");
    assert_eq!(s.moves(), 1);
    // The result of the last move: its action, reward and the state it led to.
    let result = s.js("return document.getElementById('result').textContent;");
    assert!(
        result.as_str().unwrap().contains("points, moved"),
        "{result}"
    );
    s.click("#fwd");
    s.click("#fwd");
    assert_eq!(s.moves(), 3);
    s.click("#back");
    assert_eq!(s.moves(), 2);
    let state = s.js("return document.getElementById('state').textContent;");
    assert!(state.as_str().unwrap().contains('('), "{state}");
    // The highlighted row is the current state's.
    let row = s.js("return document.querySelector('tr.cur th').textContent;");
    assert!(
        state.as_str().unwrap().starts_with(row.as_str().unwrap()),
        "{row} vs {state}"
    );

    // Scrub: set the bar as a user would (an input event) and by clicking its middle.
    let v = s.js(
        "const r = document.getElementById('scrub'); r.value = 300; \
         r.dispatchEvent(new Event('input', { bubbles: true })); return document.body.dataset.move;",
    );
    assert_eq!(v, "300");
    s.click("#scrub");
    let mid = s.moves();
    assert!(
        (mid - 250).abs() <= 12,
        "clicking the scrub bar's middle gave move {mid}"
    );

    // Keyboard: arrows step, space plays and pauses, Home/End jump.
    s.js("document.activeElement.blur(); return 0;");
    s.key("\u{E014}"); // ArrowRight
    assert_eq!(s.moves(), mid + 1);
    s.key("\u{E012}"); // ArrowLeft
    s.key("\u{E012}");
    assert_eq!(s.moves(), mid - 1);
    s.key("\u{E00D}"); // space: play
    assert_eq!(s.js("return document.body.dataset.playing;"), "1");
    std::thread::sleep(Duration::from_millis(800));
    s.key("\u{E00D}"); // space: pause
    assert_eq!(s.js("return document.body.dataset.playing;"), "0");
    let after = s.moves();
    assert!(after > mid, "space did not play: {mid} -> {after}");
    s.key("\u{E010}"); // End
    assert_eq!(s.moves(), 501);
    // Play at the end starts again from the first move.
    s.click("#play");
    assert_eq!(s.js("return document.body.dataset.playing;"), "1");
    s.click("#play");
    let again = s.moves();
    assert!(again < 100, "Play at the end went to move {again}");
    s.js("document.activeElement.blur(); return 0;");
    s.key("\u{E011}"); // Home
    assert_eq!(s.moves(), 0);

    // The play button advances data-move; faster at a higher speed.
    s.click("#play");
    assert_eq!(
        s.js("return document.body.dataset.playing;"),
        "1",
        "10 moves/s: not playing"
    );
    std::thread::sleep(Duration::from_millis(700));
    s.click("#play");
    assert_eq!(
        s.js("return document.body.dataset.playing;"),
        "0",
        "10 moves/s: not paused"
    );
    let slow = s.moves();
    assert!(slow >= 2, "play advanced only to {slow}");
    s.js("const e = document.getElementById('speed'); e.value = '500'; e.dispatchEvent(new Event('change')); return 0;");
    s.click("#play");
    assert_eq!(
        s.js("return document.body.dataset.playing;"),
        "1",
        "500 moves/s: not playing"
    );
    // Paused as soon as it has gone 60 moves past `slow`, polled rather than after a fixed
    // sleep: the replay is time-based, so a browser stalled by a loaded machine could reach
    // the last move (501) during a fixed sleep, and a click at the end restarts it instead.
    let waited = Instant::now();
    // (One attribute read per poll: `moves()` compares two, which a tick may part while it plays.)
    let playing_move = || -> i64 {
        let v = s.js("return document.body.dataset.move;");
        v.as_str().unwrap().parse().unwrap()
    };
    while playing_move() - slow < 60 && waited.elapsed() < Duration::from_secs(10) {
        std::thread::sleep(Duration::from_millis(20));
    }
    // The pause is clicked in the page's own task, reading the move first: no tick can come
    // between. If a stall let the replay reach its last move first (a click there restarts
    // it), the second click pauses the restarted replay, and that pause is what is checked.
    let pause = || -> (i64, String) {
        let v = s.js("const m = document.body.dataset.move; document.getElementById('play').click(); return m + ',' + document.body.dataset.playing;");
        let (m, playing) = v.as_str().unwrap().split_once(',').unwrap();
        (m.parse().unwrap(), playing.to_string())
    };
    let (reached, mut playing) = pause();
    let mut at = reached;
    if at >= 501 && playing == "1" {
        (at, playing) = pause();
    }
    assert_eq!(playing, "0", "500 moves/s: not paused (at move {at})");
    assert!(at < 501, "500 moves/s: paused at the end ({at})");
    assert_eq!(s.moves(), at, "the paused replay moved on");
    assert!(
        reached - slow > 50,
        "500 moves/s advanced {slow} -> {reached}"
    );

    // A different move draws a different picture.
    s.js("const r = document.getElementById('scrub'); r.value = 400; r.dispatchEvent(new Event('input')); return 0;");
    assert_eq!(s.moves(), 400);
    let shot400 = s.screenshot(Some("#arena"), &artefacts.join("replay-move-400.png"));
    let data400 = s.js("return document.getElementById('arena').toDataURL();");
    assert_ne!(
        data0, data400,
        "the canvas did not change between moves 0 and 400"
    );
    assert_ne!(shot0, shot400);
    s.screenshot(None, &artefacts.join("replay.png"));
    let errors = s.errors();
    assert!(
        errors.is_empty(),
        "console errors in replay.html: {errors:?}"
    );
}

/// 100 000 moves: loads, jumps to the end (the whole path drawn once), seeks back (a redraw
/// from scratch) and plays at 10 000 moves/s, each quickly.
fn check_long_replay(s: &Session, dir: &Path, artefacts: &Path) {
    let t = Instant::now();
    s.open(&dir.join("replay.html"));
    wait_until("the long replay's script", 30, || {
        s.js("return document.body.dataset.ready || '';") == "1"
    });
    let load = t.elapsed();
    assert!(
        load < Duration::from_secs(10),
        "100 000 moves took {load:?} to load"
    );
    s.js("document.activeElement.blur(); return 0;");
    let t = Instant::now();
    s.key("\u{E010}"); // End: draws the whole path
    assert_eq!(s.moves(), 99_999);
    let end = t.elapsed();
    let t = Instant::now();
    s.key("\u{E012}"); // a step back: the path is redrawn from scratch
    assert_eq!(s.moves(), 99_998);
    let back = t.elapsed();
    assert!(
        end < Duration::from_secs(3) && back < Duration::from_secs(3),
        "End {end:?}, back {back:?}"
    );
    // The policy table scrolls in its own box, the page does not scroll sideways, and the
    // current policy's column is in view.
    let v = s.js(
        "const box = document.getElementById('tablebox').getBoundingClientRect(); \
         const th = document.querySelector('th.curcol').getBoundingClientRect(); \
         return { policies: JSON.parse(document.getElementById('meta').textContent).policies.length, \
                  page: document.documentElement.scrollWidth, win: document.documentElement.clientWidth, \
                  inner: document.getElementById('tablebox').scrollWidth, outer: document.getElementById('tablebox').clientWidth, \
                  left: th.left >= box.left - 1, right: th.right <= box.right + 1 };",
    );
    assert!(
        v["page"].as_f64() <= v["win"].as_f64(),
        "the page scrolls sideways: {v}"
    );
    assert_eq!(
        (v["left"].clone(), v["right"].clone()),
        (json!(true), json!(true)),
        "{v}"
    );
    // However wide the table (23 policies here), its box is no wider than the page.
    assert!(v["outer"].as_f64() <= v["win"].as_f64(), "{v}");
    // At the last of 100 000 moves the arena is still readable: visits are shaded in many
    // tones (a heat map), not one solid colour.
    let tones = s.js(
        "const c = document.getElementById('arena'); \
         const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; \
         const seen = new Set(); for (let i = 0; i < d.length; i += 4 * 3) seen.add(d[i] << 16 | d[i+1] << 8 | d[i+2]); \
         return seen.size;",
    );
    assert!(
        tones.as_u64().unwrap() > 40,
        "only {tones} colours after 100 000 moves"
    );
    s.key("\u{E011}"); // Home
    s.js("const e = document.getElementById('speed'); e.value = '10000'; return 0;");
    s.key("\u{E00D}");
    std::thread::sleep(Duration::from_millis(1000));
    s.key("\u{E00D}");
    let played = s.moves();
    assert!(
        played > 2_000,
        "10 000 moves/s played only {played} moves in a second"
    );
    s.screenshot(None, &artefacts.join("replay-100000.png"));
    let errors = s.errors();
    assert!(
        errors.is_empty(),
        "console errors in the long replay: {errors:?}"
    );
    eprintln!(
        "100 000-move replay: load {load:?}, End {end:?}, step back {back:?}, {played} moves played in 1 s"
    );
}
