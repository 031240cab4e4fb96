#!/usr/bin/env python3
"""Proves the docs checker can fail: pages in a temporary directory with a wrong output, a
stale shown value, a comparison that parts from the notes, unsupported shell syntax, a wrong or
failing Python example and a path that does not exist, each
reported with its file and line; --update repairs what it can. Usage: test_check_docs.py BINARY"""
import contextlib
import io
import pathlib
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import check_docs  # noqa: E402

BINARY = None
CMD = "./build/bin/flightsim trim data/b747-cruise.yaml --load-factor 2 2>&1; echo \"exit $?\""
RIGHT = "flightsim: no trim: throttle 1.60215 is beyond its limit [0, 1] by 0.602151\nexit 2\n"
ROLL = 'cmd="modes data/b747-derivatives.yaml --json" path=lateral.modes[name=roll].eigenvalue_nondimensional.re'


class CheckDocsTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.page = pathlib.Path(self.dir.name) / "page.md"

    def tearDown(self):
        self.dir.cleanup()

    def run_checker(self, *flags):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            status = check_docs.main([*flags, "--binary", BINARY, str(self.page)])
        return status, out.getvalue()

    def test_right_output_passes(self):
        self.page.write_text(f"text\n\n```\n$ {CMD}\n{RIGHT}```\n")
        self.assertEqual(self.run_checker("--check")[0], 0)

    def test_wrong_output_fails_with_file_and_line_and_update_repairs_it(self):
        self.page.write_text(f"title\n\n```\n$ {CMD}\n{RIGHT.replace('1.60215', '1.6')}```\n")
        status, report = self.run_checker("--check")
        self.assertEqual(status, 1)
        self.assertIn(f"{self.page}:3: example out of date", report)
        self.assertEqual(self.run_checker("--update")[0], 0)
        self.assertIn(RIGHT, self.page.read_text())
        self.assertEqual(self.run_checker("--check")[0], 0)

    def test_comparison_that_parts_from_the_notes_fails_even_under_update(self):
        # flightsim's roll root is -0.0711739; the notes print -7.11989e-2 (0.04 % apart).
        self.page.write_text(f"| roll | <!-- compare notes=-0.0700 tol=0.1% {ROLL} -->-0.0711739 |\n")
        for mode in ("--check", "--update"):
            status, report = self.run_checker(mode)
            self.assertEqual(status, 1)
            self.assertIn(f"{self.page}:1: flightsim -0.0711739 parts from the notes' -0.0700", report)

    def test_comparison_within_tolerance_passes_and_stale_shown_value_is_rewritten(self):
        self.page.write_text(f"roll <!-- compare notes=-7.11989e-2 tol=0.1% {ROLL} -->-0.07 here\n")
        status, report = self.run_checker("--check")
        self.assertEqual(status, 1)
        self.assertIn(f"{self.page}:1: shown value -0.07 is out of date: -0.0711739", report)
        self.assertEqual(self.run_checker("--update")[0], 0)
        self.assertIn("-->-0.0711739 here", self.page.read_text())

    def test_unsupported_shell_syntax_is_refused(self):
        self.page.write_text("```\n$ ./build/bin/flightsim trim data/b747-cruise.yaml > /tmp/x && ls\n```\n")
        status, report = self.run_checker("--check")
        self.assertEqual(status, 1)
        self.assertIn(f"{self.page}:1: unsupported", report)

    def test_python_example_is_run_and_a_wrong_output_fails_and_is_repaired(self):
        example = "<!-- python-example -->\n```python\nprint(6 * 7)\n```\n\n```text\n{}```\n"
        self.page.write_text("intro\n\n" + example.format("41\n"))
        status, report = self.run_checker("--check", "--python", sys.executable)
        self.assertEqual(status, 1)
        self.assertIn(f"{self.page}:3: Python example out of date", report)
        self.assertEqual(self.run_checker("--update", "--python", sys.executable)[0], 0)
        self.assertIn(example.format("42\n"), self.page.read_text())
        self.assertEqual(self.run_checker("--check", "--python", sys.executable)[0], 0)

    def test_python_example_that_raises_fails_with_its_last_line(self):
        self.page.write_text("<!-- python-example -->\n```python\nraise ValueError('no')\n```\n\n```text\n```\n")
        status, report = self.run_checker("--check", "--python", sys.executable)
        self.assertEqual(status, 1)
        self.assertIn(f"{self.page}:1: Python example exited 1: ValueError: no", report)

    def test_a_path_that_does_not_exist_fails_and_one_that_does_passes(self):
        (pathlib.Path(self.dir.name) / "there.md").write_text("x\n")
        self.page.write_text("See [here](there.md#a), [gone](gone.md), `src/trim.cpp`,\n"
                             "`src/no_such_file.cpp:12`, `tests/test_*.cpp` and `src/X.cpp`.\n")
        status, report = self.run_checker("--check")
        self.assertEqual(status, 1)
        self.assertIn(f"{self.page}:1: no such file or folder: gone.md", report)
        self.assertIn(f"{self.page}:2: no such file or folder: src/no_such_file.cpp", report)
        self.assertEqual(report.count("no such file or folder"), 2, report)


if __name__ == "__main__":
    BINARY = sys.argv.pop(1)
    unittest.main()
