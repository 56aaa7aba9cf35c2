"""Writes each class docstring of the stubs (`python/animat/_animat.pyi`) as the doc
comment of its Rust struct in `crates/py/src`: pyo3 shows a struct's doc comment as the
class's `__doc__` (and ignores the constructor's), so `help(animat.World)` then shows the
arguments. Run from the repository root after editing a class docstring in the stubs;
`tests/test_stubs.py` checks that the two agree.

    python3 tools/stub_docs.py
"""

import ast
import pathlib
import re

stub = ast.parse(open("python/animat/_animat.pyi").read())
docs = {n.name: ast.get_docstring(n, clean=True) for n in stub.body if isinstance(n, ast.ClassDef)}
changed = []
for f in pathlib.Path("crates/py/src").glob("*.rs"):
    lines = f.read_text().split("\n")
    out: list[str] = []
    i = 0
    touched = False
    while i < len(lines):
        line = lines[i]
        m = re.match(r"#\[pyclass\(", line)
        if m:
            # find the struct name after the attribute(s)
            j = i
            while not re.match(r"pub (struct|enum) (\w+)", lines[j]):
                j += 1
            name = re.match(r"pub (struct|enum) (\w+)", lines[j]).group(2)
            d = docs.get(name)
            if d:
                # Replace the doc comment just above the attribute.
                while out and out[-1].startswith("///"):
                    out.pop()
                for dl in d.split("\n"):
                    out.append(("/// " + dl).rstrip())
                touched = True
                changed.append(name)
        out.append(line)
        i += 1
    if touched:
        f.write_text("\n".join(out))
print(f"{len(changed)} struct docs written: {', '.join(sorted(changed))}")
