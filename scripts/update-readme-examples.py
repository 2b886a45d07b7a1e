#!/usr/bin/env python3
"""Rewrites the JSON block after each `curl` example in README.md with the service's real
answer. Usage: start the service on localhost:8080 (`cargo run --release`), then run
`scripts/update-readme-examples.py`. tests/api/readme.rs checks the README stays true."""
import json
import re
import sys
import urllib.error
import urllib.request
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"
BLOCK = re.compile(r"```sh\n(curl -s [^\n]*)\n```\n```(json|csv)\n(.*?)```", re.S)


def run(command: str, kind: str) -> str:
    url = "http://" + command.split()[2].strip("'")
    body = re.search(r"-d '(.*)'$", command)
    headers = {"content-type": "application/json"} if body else {}
    if kind == "csv":
        headers["accept"] = "text/csv"
    data = body.group(1).encode() if body else None
    request = urllib.request.Request(url, data=data, headers=headers)
    try:
        with urllib.request.urlopen(request, timeout=30) as response:
            text = response.read()
    except urllib.error.HTTPError as error:
        text = error.read()
    if kind == "csv":
        return text.decode()
    return json.dumps(json.loads(text), indent=2, ensure_ascii=False) + "\n"


def main() -> int:
    readme = README.read_text()
    updated = BLOCK.sub(
        lambda m: f"```sh\n{m.group(1)}\n```\n```{m.group(2)}\n{run(m.group(1), m.group(2))}```", readme
    )
    README.write_text(updated)
    print("README examples updated" if updated != readme else "README examples already current")
    return 0


if __name__ == "__main__":
    sys.exit(main())
