"""Many refused runs in one QGIS process, each as `qgis_process run` makes it, for the corpus of broken inputs.

A QGIS start-up costs seconds; a corpus of dozens of cases, each refused before any work, need not pay it for
each case when what is tested is the refusal, not the start-up (tests/helpers.py `run_in_one_qgis` runs this).
Run by QGIS's own Python, offscreen:
    python3 tests/one_qgis.py PLUGINS_FOLDER RUNS.json
RUNS.json holds [[algorithm, {KEY: VALUE}], ...] with the values as strings, as qgis_process takes them from
its command line. Prints one JSON list on its last line: [[succeeded, results or None, log and error], ...].
"""

import json
import sys

from fresh_qgis import start_qgis


def run(algorithm, parameters):
    import processing
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    class Log(QgsProcessingFeedback):
        text = ""

        def reportError(self, error, fatal=False):
            self.text += error + "\n"

        def pushInfo(self, info):
            self.text += info + "\n"

    feedback = Log()
    try:
        results = processing.run(algorithm, parameters, feedback=feedback)
    except QgsProcessingException as error:
        return [False, None, f"{feedback.text}{error}"]
    return [True, {k: str(v) for k, v in results.items()}, feedback.text]


def main(plugins, runs_file):
    app = start_qgis(plugins)
    with open(runs_file, encoding="utf-8") as handle:
        runs = json.load(handle)
    print(json.dumps([run(algorithm, parameters) for algorithm, parameters in runs]))
    app.exitQgis()


if __name__ == "__main__":
    main(*sys.argv[1:])
