"""Write metadata.txt's changelog= from CHANGELOG.md's released sections (the plugin manager shows it).

Each '## <version> — <date>' section becomes '<version> (<date>)' and its entries one line each, without
Markdown. Usage: python3 scripts/metadata_changelog.py [--check]; --check exits 1 when metadata.txt differs.
"""

import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHANGELOG = os.path.join(ROOT, "CHANGELOG.md")
METADATA = os.path.join(ROOT, "metadata.txt")
RELEASE = re.compile(r"^## (\d[\w.]*) — (\d{4}-\d{2}-\d{2})\s*$")
INDENT = "    "  # a continuation line of an entry in metadata.txt


def plain(text):
    """Markdown's code and emphasis marks removed, whitespace made single; '%' doubled, as the plugin
    manager's configparser reads it."""
    return " ".join(re.sub(r"[`*]", "", text).split()).replace("%", "%%")


def releases(markdown):
    """[(version, date, [entry])] of the released sections, newest first (Unreleased is left out)."""
    found, entries = [], None
    for line in markdown.splitlines():
        if line.startswith("## "):
            match = RELEASE.match(line)
            entries = [] if match else None
            if match:
                found.append((match[1], match[2], entries))
        elif entries is not None and line.startswith("- "):
            entries.append(line[2:])
        elif entries is not None and entries and line.startswith("  "):
            entries[-1] += " " + line.strip()
    return [(version, date, [plain(entry) for entry in entries]) for version, date, entries in found]


def changelog_entry(markdown):
    lines = []
    for version, date, entries in releases(markdown):
        lines += [f"{version} ({date})"] + [f"- {entry}" for entry in entries]
    return "changelog=" + "".join(f"\n{INDENT}{line}" for line in lines) + "\n"


def with_changelog(metadata, entry):
    """metadata.txt's text with its changelog= entry (and its continuation lines) replaced, or added at the end."""
    pattern = re.compile(r"^changelog=.*\n(?:[ \t]+.*\n)*", re.MULTILINE)
    return pattern.sub(lambda _: entry, metadata) if pattern.search(metadata) else metadata + entry


def main(check):
    entry = changelog_entry(open(CHANGELOG, encoding="utf-8").read())
    current = open(METADATA, encoding="utf-8").read()
    wanted = with_changelog(current, entry)
    if check:
        if wanted != current:
            sys.exit("metadata.txt: changelog= differs from CHANGELOG.md (run scripts/metadata_changelog.py)")
        return
    with open(METADATA, "w", encoding="utf-8") as handle:
        handle.write(wanted)


if __name__ == "__main__":
    main("--check" in sys.argv[1:])
