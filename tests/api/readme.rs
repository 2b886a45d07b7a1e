//! The README's examples are real: each `curl` block followed by a `json` block is run against
//! the service and its answer compared with the block.

use serde_json::Value;

use crate::helpers::Server;

/// What a README example expects back.
enum Expected {
    Json(Value),
    Csv(String),
}

/// (path, body, expected answer) of every example in the README: a `sh` block holding one
/// `curl` command, followed by a `json` or `csv` block.
fn examples() -> Vec<(String, Option<String>, Expected)> {
    let readme = include_str!("../../README.md");
    let mut out = Vec::new();
    let mut lines = readme.lines().peekable();
    while let Some(line) = lines.next() {
        if line.trim() != "```sh" {
            continue;
        }
        let command: Vec<&str> = lines.by_ref().take_while(|l| l.trim() != "```").collect();
        let command = command.join(" ");
        let Some(rest) = command.trim().strip_prefix("curl -s ") else {
            continue;
        };
        let kind = match lines.peek().map(|l| l.trim()) {
            Some("```json") => "json",
            Some("```csv") => "csv",
            _ => continue,
        };
        lines.next();
        let block: Vec<&str> = lines.by_ref().take_while(|l| l.trim() != "```").collect();
        let expected = if kind == "json" {
            Expected::Json(
                serde_json::from_str(&block.join("\n")).expect("README json block parses"),
            )
        } else {
            Expected::Csv(block.iter().map(|l| format!("{l}\n")).collect())
        };
        let url = rest
            .split_whitespace()
            .next()
            .expect("url")
            .trim_matches('\'');
        let path = url.trim_start_matches("localhost:8080").to_owned();
        let body = rest
            .split_once("-d '")
            .map(|(_, b)| b.trim_end().trim_end_matches('\'').to_owned());
        out.push((path, body, expected));
    }
    out
}

/// Equal up to 1e-12 relative in every number, and equal in everything else.
fn same(a: &Value, b: &Value, at: &str) -> Result<(), String> {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (
                x.as_f64().unwrap_or(f64::NAN),
                y.as_f64().unwrap_or(f64::NAN),
            );
            if (x - y).abs() <= 1e-12 * x.abs().max(y.abs()) + 1e-300 {
                Ok(())
            } else {
                Err(format!("{at}: {x} vs {y}"))
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            let (kx, ky): (Vec<_>, Vec<_>) = (x.keys().collect(), y.keys().collect());
            if kx != ky {
                return Err(format!("{at}: keys {kx:?} vs {ky:?}"));
            }
            x.iter()
                .try_for_each(|(k, v)| same(v, &y[k], &format!("{at}/{k}")))
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .try_for_each(|(i, (u, v))| same(u, v, &format!("{at}/{i}"))),
        _ if a == b => Ok(()),
        _ => Err(format!("{at}: {a} vs {b}")),
    }
}

#[tokio::test]
async fn every_readme_example_is_the_services_real_answer() {
    let examples = examples();
    assert!(
        examples.len() >= 9,
        "found only {} examples",
        examples.len()
    );
    let s = Server::start().await;
    for (path, body, expected) in examples {
        let accept = if matches!(expected, Expected::Csv(_)) {
            "text/csv"
        } else {
            "application/json"
        };
        let request = match body {
            Some(b) => s
                .client
                .post(format!("{}{path}", s.base))
                .header("content-type", "application/json")
                .body(b),
            None => s.client.get(format!("{}{path}", s.base)),
        };
        let response = request
            .header("accept", accept)
            .send()
            .await
            .expect("request");
        let text = response.text().await.expect("body");
        match expected {
            Expected::Json(want) => {
                let got: Value = serde_json::from_str(&text).unwrap_or(Value::Null);
                if let Err(e) = same(&got, &want, "") {
                    panic!("README example {path} differs at {e}\nservice said: {text}");
                }
            }
            Expected::Csv(want) => assert_eq!(text, want, "README example {path} (CSV)"),
        }
    }
}
