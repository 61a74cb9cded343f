"""The README's Python example prints what the README says it prints."""

import re
import subprocess
import sys


def test_the_readme_s_example_prints_what_it_shows(root):
    text = (root / "README.md").read_text()
    section = text[text.index("## From Python"):]
    code = re.search(r"```python\n(.*?)```", section, re.S)
    shown = re.search(r"prints\n\n```text\n(.*?)```", section, re.S)
    assert code and shown, "the README's Python section has its example and its output"
    out = subprocess.run([sys.executable, "-c", code.group(1)], capture_output=True, text=True,
                         check=True)
    assert out.stdout == shown.group(1)
