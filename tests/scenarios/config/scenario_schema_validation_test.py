#!/usr/bin/env python3
"""Every shipped scenario validates against the shipped JSON Schema (scenarios/scenario.schema.json),
with Debian's python3-jsonschema, as an editor's YAML support would check it; and scenarios with a
typo, a value out of range or of the wrong type do not (negative controls).

  tests/scenarios/config/scenario_schema_validation_test.py <source folder>
"""
import copy
import glob
import json
import os
import re
import sys
import unittest

import jsonschema
import yaml


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML reads YAML 1.1, where 1e-3 is a string; scenario files are YAML 1.2 (yaml-cpp), as editors read them."""


Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$|^[-+]?\.(inf|Inf|INF)$|^\.(nan|NaN|NAN)$"),
    list("-+0123456789."))

SOURCE = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "..")


def load(path):
    with open(path, encoding="utf-8") as f:
        return yaml.load(f, Loader=Yaml12Loader)


class ShippedScenarios(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(os.path.join(SOURCE, "scenarios", "scenario.schema.json"), encoding="utf-8") as f:
            cls.schema = json.load(f)
        jsonschema.Draft7Validator.check_schema(cls.schema)
        cls.validator = jsonschema.Draft7Validator(cls.schema)

    def errors(self, document):
        return [f"{'.'.join(str(p) for p in e.absolute_path)}: {e.message}" for e in self.validator.iter_errors(document)]

    def test_every_shipped_scenario_validates(self):
        files = sorted(glob.glob(os.path.join(SOURCE, "scenarios", "*.yaml")))
        self.assertGreaterEqual(len(files), 11)
        for path in files:
            with self.subTest(scenario=os.path.basename(path)):
                self.assertEqual(self.errors(load(path)), [])

    def test_bad_scenarios_do_not(self):
        base = load(os.path.join(SOURCE, "scenarios", "default.yaml"))
        bad = {
            "a typo at the top": lambda d: d.update(durration=1),
            "a typo in a section": lambda d: d.setdefault("estimator", {}).update(velocity_windw=16),
            "a negative duration": lambda d: d.update(duration=-1),
            "a window out of range": lambda d: d.setdefault("estimator", {}).update(velocity_window=500),
            "an unknown preset": lambda d: d.update(noise="bogus"),
            "an unknown law": lambda d: d["controllers"][0].update(law="nope"),
            "a force of two axes": lambda d: d["pushes"][0].update(force=[1, 2]),
            "a push without its duration": lambda d: d["pushes"][0].pop("duration"),
            "a string for a number": lambda d: d.update(duration="long"),
        }
        for what, change in bad.items():
            with self.subTest(case=what):
                document = copy.deepcopy(base)
                change(document)
                self.assertNotEqual(self.errors(document), [], what)


if __name__ == "__main__":
    unittest.main(verbosity=2)
