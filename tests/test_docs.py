"""The documentation: the README quotes only figures that bench/RESULTS.md holds, every RESULTS section is dated
once, and every local link of the documents leads to a file."""

import os
import re

import pytest

from tests.helpers import ROOT

DOCUMENTS = ["README.md", "docs/user-guide.md", "docs/architecture.md", "docs/development.md"]
# a figure: a number with a decimal part, or a number with a unit of time, size, share, ratio or angle
FIGURE = re.compile(r"(?<![\w.,-])(\d[\d,]*\.\d+|\d[\d,]*(?=\s?(?:%|×|°|s\b|MiB|GiB|GB|µs|ns)))")
NUMBER = re.compile(r"(?<![\w.])\d[\d,]*(?:\.\d+)?")
VERSION = re.compile(r"\b(?:QGIS|Python|version) \d+(?:\.\d+)+")
CODE = re.compile(r"```.*?```|`[^`]*`", re.S)


def read(name):
    with open(os.path.join(ROOT, name), encoding="utf-8") as handle:
        return handle.read()


def figures(text):
    """The figures a text quotes, outside code and version numbers, as their digits: {"0.95", "1,187", ...}."""
    prose = VERSION.sub(" ", CODE.sub(" ", text))
    return set(FIGURE.findall(prose))


def test_the_figure_finder_sees_quoted_figures_and_not_code_or_versions():
    text = "took 1,187 s (0.13×), 40.7 % and 35°, quality 0.32; QGIS 3.40 and `make 12.5 s` are no figures"
    assert figures(text) == {"1,187", "0.13", "40.7", "35", "0.32"}


def test_every_figure_the_readme_quotes_is_in_the_results():
    results = set(NUMBER.findall(read("bench/RESULTS.md")))
    quoted = figures(read("README.md"))
    assert quoted, "the README quotes no figure: the finder is broken"
    assert sorted(quoted - results) == []


def test_every_results_section_names_the_date_of_its_run():
    sections = re.split(r"(?m)^## ", read("bench/RESULTS.md"))[1:]
    undated = {s.splitlines()[0]: sorted(set(re.findall(r"\b20\d\d-\d\d-\d\d\b", s))) for s in sections}
    assert {title: dates for title, dates in undated.items() if len(dates) != 1} == {}


def test_the_readme_shows_the_first_commands():
    readme = read("README.md")
    assert "make demo" in readme and "make test" in readme


@pytest.mark.parametrize("name", DOCUMENTS)
def test_every_local_link_leads_to_a_file(name):
    folder = os.path.dirname(os.path.join(ROOT, name))
    targets = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", read(name))
    missing = [t for t in targets if "://" not in t and not os.path.exists(os.path.join(folder, t))]
    assert targets and missing == []
