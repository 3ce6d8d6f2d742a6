"""tinedges:evaluateedges: known lines give known completeness, correctness, quality, per level."""

import pytest

BUFFER = 0.5


def line_layer(name, rows, with_level=True):
    from qgis.core import QgsFeature, QgsField, QgsGeometry, QgsVectorLayer
    from qgis.PyQt.QtCore import QMetaType

    layer = QgsVectorLayer("LineString?crs=EPSG:2154", name, "memory")
    if with_level:
        layer.dataProvider().addAttributes([QgsField("level", QMetaType.Type.Int)])
        layer.updateFields()
    features = []
    for level, wkt in rows:
        feature = QgsFeature(layer.fields())
        feature.setGeometry(QgsGeometry.fromWkt(wkt))
        if with_level:
            feature.setAttributes([level])
        features.append(feature)
    layer.dataProvider().addFeatures(features)
    return layer


@pytest.fixture()
def layers():
    reference = line_layer("reference", [(None, "LineString (0 0, 60 0, 100 0)")], with_level=False)
    detected = line_layer(
        "detected",
        [
            (1, "LineString (0 0.3, 50 0.3)"),
            (1, "LineString (0 10, 50 10)"),  # half found, half false
            (2, "MultiLineString ((0 -0.3, 40 -0.3), (40 -0.3, 100 -0.3))"),  # all found, 0.3 off
        ],
    )
    return detected, reference


def test_each_level_is_measured_on_its_own(provider, layers, tmp_path):
    import processing
    from qgis.core import QgsVectorLayer

    detected, reference = layers
    result = processing.run(
        "tinedges:evaluateedges",
        {
            "DETECTED": detected,
            "REFERENCE": reference,
            "BUFFER": BUFFER,
            "LEVEL_FIELD": "level",
            "TABLE": str(tmp_path / "evaluation.csv"),
        },
    )
    step = BUFFER / 4
    assert result["CORRECTNESS"] == 0.5  # level 1
    assert result["COMPLETENESS"] == pytest.approx(0.504, abs=step / 100)
    assert result["QUALITY"] == pytest.approx(50 / (200 - 50.4), abs=1e-3)
    assert result["RMS_OFFSET"] == pytest.approx(0.3)
    rows = {f["level"]: f for f in QgsVectorLayer(result["TABLE"]).getFeatures()}
    assert sorted(rows) == ["1", "2"]
    second = rows["2"]
    assert [
        float(second[name])
        for name in ("detected_length", "reference_length", "completeness", "correctness", "quality")
    ] == [100.0, 100.0, 1.0, 1.0, 1.0]
    assert float(second["rms_offset"]) == pytest.approx(0.3)


def test_without_a_level_field_all_lines_count_together(provider, layers):
    import processing

    detected, reference = layers
    result = processing.run(
        "tinedges:evaluateedges",
        {
            "DETECTED": detected,
            "REFERENCE": reference,
            "BUFFER": BUFFER,
            "LEVEL_FIELD": "",
            "TABLE": "TEMPORARY_OUTPUT",
        },
    )
    assert result["CORRECTNESS"] == 150 / 200 and result["COMPLETENESS"] == 1.0
    assert [f["level"] for f in result["TABLE"].getFeatures()] == ["all"]


def _evaluate(detected, reference, **changes):
    import processing

    return processing.run(
        "tinedges:evaluateedges",
        {"DETECTED": detected, "REFERENCE": reference, "BUFFER": BUFFER, "TABLE": "TEMPORARY_OUTPUT", **changes},
    )


def test_no_detected_line_finds_nothing_and_says_so(provider, layers):
    from qgis.core import QgsProcessingFeedback

    class Warnings(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.warnings = []

        def pushWarning(self, text):
            self.warnings.append(text)

    _, reference = layers
    feedback = Warnings()
    import processing

    result = processing.run(
        "tinedges:evaluateedges",
        {"DETECTED": line_layer("none", []), "REFERENCE": reference, "BUFFER": BUFFER, "TABLE": "TEMPORARY_OUTPUT"},
        feedback=feedback,
    )
    assert (result["COMPLETENESS"], result["QUALITY"]) == (0.0, 0.0)
    (row,) = result["TABLE"].getFeatures()
    assert (row["level"], row["detected_length"], row["reference_length"]) == ("all", 0.0, 100.0)
    assert feedback.warnings == ["The detected edges hold no line: completeness and quality are 0."]


def test_a_circular_reference_is_measured_along_its_arc(provider):
    reference = line_layer("arc", [(None, "CircularString (0 0, 100 100, 200 0)")], with_level=False)
    result = _evaluate(reference, reference)
    (row,) = result["TABLE"].getFeatures()
    assert row["reference_length"] == pytest.approx(100 * 3.14159265, abs=BUFFER / 10)  # not the chords' 282.8
    figures = (result["COMPLETENESS"], result["CORRECTNESS"], result["QUALITY"])
    assert figures == pytest.approx((1.0, 1.0, 1.0), abs=1e-12) and max(figures) <= 1.0


def test_a_reference_in_an_undefined_geographic_crs_is_a_clear_error(provider, layers):
    from qgis.core import QgsCoordinateReferenceSystem, QgsProcessingException

    detected, _ = layers
    reference = line_layer("undefined", [(None, "LineString (450000 5400000, 450100 5400000)")], with_level=False)
    reference.setCrs(
        QgsCoordinateReferenceSystem.fromWkt(
            'GEOGCS["Undefined geographic SRS",DATUM["unknown",SPHEROID["unknown",6378137,298.257223563]],'
            'PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433]]'
        )
    )
    with pytest.raises(QgsProcessingException, match=r"^The reference lines cannot be brought from their CRS"):
        _evaluate(detected, reference)
