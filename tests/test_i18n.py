"""What the user reads in another locale: tr_format's numbers in QLocale's separators, core's Messages translated,
and a run's log in Slovak."""

import pytest

import synthetic
from tin_edge_detection.core.i18n import Message

SLOVAK = ("Slovak", "Slovakia")
ENGLISH = ("English", "UnitedStates")


@pytest.fixture
def default_locale(qgis_processing):
    """Sets QLocale's default (language, country) for the test, as QGIS does from its locale setting."""
    from qgis.PyQt.QtCore import QLocale

    saved = QLocale()

    def use(language, country):
        QLocale.setDefault(QLocale(getattr(QLocale.Language, language), getattr(QLocale.Country, country)))
        return QLocale()

    yield use
    QLocale.setDefault(saved)


def test_slovak_numbers_take_qlocales_separators(default_locale):
    from tin_edge_detection.algorithms.i18n import number_list, tr_format

    locale = default_locale(*SLOVAK)
    group = locale.groupSeparator()
    assert group not in (",", ".") and locale.decimalPoint() == ","
    assert tr_format("{:,} faces", 1234567) == f"1{group}234{group}567 faces"
    assert tr_format("{:.2f}°", 0.25) == "0,25°"
    assert (
        tr_format("{:,.1f} m, {:.1%}, {:g}, {}", 12345.678, 0.256, 1e-7, 0.5) == f"12{group}345,7 m, 25,6%, 1e-07, 0,5"
    )
    assert tr_format("{} s, {:d}", 1234, 1234) == "1234 s, 1234"  # grouped only where the spec has ','
    assert number_list([1000, 20]) == f"1{group}000, 20"


@pytest.mark.parametrize("language, country", [ENGLISH, ("C", "AnyCountry")])
def test_english_numbers_are_pythons(default_locale, language, country):
    from tin_edge_detection.algorithms.i18n import tr_format

    default_locale(language, country)
    assert tr_format("{:,} faces", 1234567) == "1,234,567 faces"
    assert tr_format("{:.2f}°", 0.25) == "0.25°"
    values = (12345.678, 0.256, 1e-7, 0.5, 3.0, 12345, 255, "text", True, 2.5e-5, 7)
    template = "{:,.1f} m, {:.1%}, {:g}, {}, {:+.1f}, {:>8,}, {:#x}, {:>6}, {}, {:.3E}, {:n}"
    assert tr_format(template, *values) == template.format(*values)
    with pytest.raises(ValueError):
        tr_format("{:d}", 1.5)  # as str.format


@pytest.fixture
def qgis_translation(qgis_processing):
    """QGIS's translation set for the test, as `qgis --lang` sets it, and back after it."""
    from qgis.core import QgsApplication

    saved = QgsApplication.instance().translation()
    yield QgsApplication.setTranslation
    QgsApplication.setTranslation(saved)


def test_without_a_locale_the_numbers_follow_the_language_qgis_shows(default_locale, qgis_translation):
    """`qgis --lang sk` on a system without a locale (C): Slovak text, and Slovak numbers with it."""
    from tin_edge_detection.algorithms.i18n import language, tr_format

    default_locale("C", "AnyCountry")
    qgis_translation("sk")
    assert tr_format("{:,} faces, {:.2f}°, {:.1f} %", 34378, 7.96, 82.0) == "34\u00a0378 faces, 7,96°, 82,0 %"
    assert language() == "sk"
    default_locale(*ENGLISH)  # a locale of its own (QGIS's number setting, or the system's) is kept
    assert tr_format("{:,} faces, {:.2f}°", 34378, 7.96) == "34,378 faces, 7.96°"


def test_a_message_inside_a_message_is_localised_too(default_locale):
    from tin_edge_detection.algorithms.i18n import localise

    group = default_locale(*SLOVAK).groupSeparator()
    inner = Message("{:,} bytes", 4096)
    assert localise(Message("{} of {:.1f} GiB", inner, 1.5)) == f"4{group}096 bytes of 1,5 GiB"
    assert str(Message("{} of {:.1f} GiB", inner, 1.5)) == "4,096 bytes of 1.5 GiB"


def test_core_lines_are_translated_with_slovak_numbers(default_locale, slovak):
    from tin_edge_detection.algorithms.i18n import localise
    from tin_edge_detection.core.cleaning import CleanReport

    report = CleanReport(12345, 24000, 5, 6, 7, 8, 12332, 23987)
    group = default_locale(*SLOVAK).groupSeparator()
    lines = [localise(line) for line in report.lines()]
    assert lines[0] == f"Sieť pred čistením: 12{group}345 vrcholov, 24{group}000 trojuholníkov"
    assert lines[-1] == f"Sieť po čistení: 12{group}332 vrcholov, 23{group}987 trojuholníkov"


def test_suggestion_labels_take_the_translation_and_the_locales_numbers(default_locale, slovak):
    from tin_edge_detection.algorithms.i18n import localise
    from tin_edge_detection.core.histogram import SUGGESTION_METHODS

    default_locale(*SLOVAK)
    assert SUGGESTION_METHODS["mad"].label_with(2.5, 7.5, localise) == "medián + 2,5·1,4826·MAD"
    assert SUGGESTION_METHODS["top_percent"].label_with(2.5, 7.5, localise) == "najstrmších 7,5 %"
    assert SUGGESTION_METHODS["top_percent"].label_with(2.5, 7.5) == "top 7.5 %"


def test_core_lines_stay_english_without_the_translation(default_locale):
    from tin_edge_detection.algorithms.i18n import localise
    from tin_edge_detection.core.cleaning import CleanReport

    default_locale(*ENGLISH)
    report = CleanReport(12345, 24000, 5, 6, 7, 8, 12332, 23987)
    assert localise(report.lines()[0]) == "Mesh before cleaning: 12,345 vertices, 24,000 faces"


def test_a_slovak_run_logs_core_lines_in_slovak(provider, default_locale, slovak, tmp_path):
    import processing
    from qgis.core import QgsCoordinateReferenceSystem, QgsProcessingFeedback

    from tin_edge_detection.core.mesh_io import write_ply

    vertices, faces = synthetic.terrace_quarry_terrain(size=200.0, spacing=2.0)
    path = str(tmp_path / "terrain.ply")
    write_ply(path, vertices + [450000.0, 5400000.0, 0.0], faces, QgsCoordinateReferenceSystem("EPSG:32632").toWkt())
    messages = []

    class Recorder(QgsProcessingFeedback):
        def pushInfo(self, text):
            messages.append(text)

    group = default_locale(*SLOVAK).groupSeparator()
    params = {"INPUT": path, "THRESHOLD": 30.0, "EDGES": str(tmp_path / "edges.gpkg")}
    result = processing.run("tinedges:detectedges", params, feedback=Recorder())
    n = f"{len(vertices):,}".replace(",", group)
    m = f"{len(faces):,}".replace(",", group)
    assert len(vertices) >= 1000 and f"Sieť pred čistením: {n} vrcholov, {m} trojuholníkov" in messages
    percent = f"{result['SELECTED_PERCENT']:.2f}".replace(".", ",")
    assert any(line.endswith(f"({percent} %)") for line in messages), messages


def test_a_slovak_report_reads_in_slovak_with_decimal_commas(provider, default_locale, slovak, tmp_path):
    import processing

    from tin_edge_detection.core.mesh_io import write_ply

    vertices, faces = synthetic.terrace_quarry_terrain(size=200.0, spacing=2.0)
    path = str(tmp_path / "terrain.ply")
    write_ply(path, vertices, faces)
    group = default_locale(*SLOVAK).groupSeparator()
    params = {"INPUT": [path], "THRESHOLD": 30.0, "OUTPUT_HTML": str(tmp_path / "report.html")}
    result = processing.run("tinedges:anglehistogram", {**params, "OUTPUT_IMAGE": str(tmp_path / "figure.svg")})
    page = open(result["OUTPUT_HTML"], encoding="utf-8").read()
    assert '<html lang="sk">' in page and "<h1>Histogramy uhlov medzi normálami</h1>" in page
    assert "<th>Vnútorné hrany</th>" in page and "<dt>Horných p % (predvolený)</dt>" in page
    assert "<th>medián + 3·1,4826·MAD</th>" in page
    percent = f"{result['PERCENT_ABOVE']:.2f}".replace(".", ",")
    assert f"<td>{percent}</td>" in page  # the table's % above
    assert f"<td>{len(faces):,}</td>".replace(",", group) in page
    caption = "Úroveň 1 — terrain.ply: relatívna početnosť uhlov medzi normálami (stĺpce)"
    assert caption in page and "ktorú prekračuje" in page
    figure = (tmp_path / "figure.svg").read_text(encoding="utf-8")
    for text in (
        "Uhol medzi normálami (°)",
        "Kumulatívny podiel hrán (%)",
        f"Prahová hodnota 30° ({percent} % nad ňou)",
    ):
        assert text in page and text in figure  # the inline figure and the figure file


def test_the_hierarchy_reports_its_edge_type_as_the_dialog_names_it(provider, slovak):
    from qgis.core import QgsApplication

    algorithm = QgsApplication.processingRegistry().createAlgorithmById("tinedges:edgehierarchy")
    assert algorithm._report_settings(30.0, "rosin", "all") == [
        ("Prahová hodnota", "30° na každej úrovni"),
        ("Hrany", "Všetky"),
    ]
