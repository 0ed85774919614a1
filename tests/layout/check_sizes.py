#!/usr/bin/python3
"""Checks the size limits (README "Layout"): no function over 80 lines and no source file over 600
lines, for every C++ and Python file outside tests/ (apps, benchmark, demos, include, python, scripts, src).

A function's length is counted from the line its name is on to the line of its closing brace (C++)
or its last statement (Python), both inclusive, so a signature over several lines counts too.
C++ is read by a small scanner (comments, strings and preprocessor lines blanked, braces matched,
a brace block is a function body when what precedes it ends like a parameter list), which takes
under a second on the whole tree; clang-tidy's readability-function-size would need many minutes on
2 cores. On this tree both find the same functions over 45 lines, this count being clang-tidy's
(body lines) plus the lines from the name to the opening brace.

Files named in size-allowlist.txt (beside this script) may exceed the limits, but each must still
exceed one, or the check fails, so that the list cannot outlive its reason.

Usage: check_sizes.py [ROOT]      check the tree at ROOT (default: this project)
       check_sizes.py --self-test check the checker on a generated tree with known violations
Exit code 1 with one line per violation, 0 when the tree is clean.
"""
import ast
import pathlib
import re
import sys
import tempfile

MAX_FUNCTION_LINES = 80
MAX_FILE_LINES = 600
TOPS = ("apps", "benchmark", "demos", "include", "python", "scripts", "src")
CXX_SUFFIXES = (".cpp", ".cc", ".h", ".hpp")
ALLOWLIST = pathlib.Path(__file__).resolve().with_name("size-allowlist.txt")

_RAW_STRING = re.compile(r'R"([^()\\ ]{0,16})\(.*?\)\1"', re.S)
_TOKEN = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|(?<![\w\'])\'(?:\\.|[^\'\\\n])+\'', re.S)
_SCOPE = re.compile(r"\b(namespace|class|struct|union|enum|extern)\b")
_QUALIFIERS = re.compile(r"(\s*(const|override|final|mutable|volatile|noexcept)\b|\s*&&?)*\s*(->[^{};()]*)?\s*")
_NOEXCEPT = re.compile(r"\bnoexcept\s*\([^()]*\)$")
_ACCESS = re.compile(r"\s*(public|protected|private)\s*:(?!:)")
_NAME = re.compile(r"(operator\s*\(\s*\)|operator\s*[^\s\w(]+|operator\s+[\w:]+|~?[\w:]+)\s*$")


def _blank(match):
    return "".join(c if c == "\n" else " " for c in match.group(0))


def strip_cxx(text):
    """Returns text with comments, string and character literals and preprocessor lines blanked
    (newlines kept, so positions and line numbers stay those of the file)."""
    text = _RAW_STRING.sub(_blank, text)
    text = _TOKEN.sub(_blank, text)
    lines = text.split("\n")
    continued = False
    for i, line in enumerate(lines):
        if continued or line.lstrip().startswith("#"):
            continued = line.endswith("\\")
            lines[i] = " " * len(line)
    return "\n".join(lines)


def _strip_templates(head):
    """Removes template<...> prefixes, so that 'template <class T> void f()' is no class."""
    while True:
        m = re.search(r"\btemplate\s*<", head)
        if not m:
            return head
        depth, i = 1, m.end()
        while i < len(head) and depth:
            depth += {"<": 1, ">": -1}.get(head[i], 0)
            i += 1
        head = head[: m.start()] + " " + head[i:]


def _strip_trailing(signature):
    """Removes what may follow a parameter list (const, noexcept(...), override, -> type, ...)."""
    signature = signature.rstrip()
    end = signature.rfind(")")
    if end < 0 or not _QUALIFIERS.fullmatch(signature, end + 1):
        return signature
    noexcept = _NOEXCEPT.search(signature, 0, end + 1)
    return _strip_trailing(signature[: noexcept.start()]) if noexcept else signature[: end + 1]


def _split_init_list(head):
    """Returns (signature, True) when head holds a constructor's ') :' initialiser list."""
    depth = 0
    for i, c in enumerate(head):
        if c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
        elif c == ":" and depth == 0 and head[i - 1 : i] != ":" and head[i + 1 : i + 2] != ":":
            if head[:i].rstrip().endswith(")") or _strip_trailing(head[:i]).endswith(")"):
                return head[:i], True
    return head, False


def classify(head):
    """Returns ('scope', None), ('function', name) or ('other', None) for the text before a brace."""
    head = _strip_templates(head)
    access = _ACCESS.match(head)
    head = head[access.end():] if access else head
    before_paren = head.split("(", 1)[0]
    if _SCOPE.search(before_paren):
        return ("other" if re.search(r"\benum\b", before_paren) else "scope"), None
    signature, _ = _split_init_list(head)
    signature = _strip_trailing(signature)
    if not signature.endswith(")"):
        return "other", None
    depth, i = 0, len(signature) - 1
    while i >= 0:
        depth += {")": 1, "(": -1}.get(signature[i], 0)
        if depth == 0:
            break
        i -= 1
    name = _NAME.search(signature[:i])
    if not name or re.search(r"\]\s*$", signature[:i]):
        return "function", "lambda"
    return "function", re.sub(r"\s+", "", name.group(1))


def _match_brace(text, i):
    depth = 0
    while i < len(text):
        if text[i] == "{":
            depth += 1
        elif text[i] == "}":
            depth -= 1
            if depth == 0:
                return i
        i += 1
    return len(text) - 1


def cxx_functions(text):
    """Yields (name, first line, last line) of every function defined in C++ source text,
    including members defined in a class and lambdas at namespace scope (not nested ones, which
    count in their function)."""
    text = strip_cxx(text)
    line_of = [0] * (len(text) + 1)
    line = 1
    for i, c in enumerate(text):
        line_of[i] = line
        line += c == "\n"
    line_of[len(text)] = line

    def scan(start, end):
        head_start = start
        i = start
        while i < end:
            c = text[i]
            if c in ";}":
                head_start = i + 1
            elif c == "{":
                access = _ACCESS.match(text, head_start)
                head_start = access.end() if access else head_start
                head = text[head_start:i]
                kind, name = classify(head)
                if kind == "function" and _split_init_list(_strip_templates(head))[1] and re.search(r"[\w>]\s*$", head):
                    i = _match_brace(text, i) + 1  # a member's brace initialiser in the list
                    continue
                close = _match_brace(text, i)
                if kind == "scope":
                    yield from scan(i + 1, close)
                elif kind == "function":
                    first = head_start + len(head) - len(head.lstrip())
                    yield name, line_of[first], line_of[close]
                head_start = close + 1
                i = close
            i += 1

    yield from scan(0, len(text))


def python_functions(text, path):
    for node in ast.walk(ast.parse(text, str(path))):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node.name, node.lineno, node.end_lineno


def violations(path, rel):
    """Returns the size violations of one file, as messages."""
    text = path.read_text(errors="replace")
    found = []
    count = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
    if count > MAX_FILE_LINES:
        found.append(f"{rel}: {count} lines (at most {MAX_FILE_LINES})")
    functions = python_functions(text, path) if path.suffix == ".py" else cxx_functions(text)
    for name, first, last in functions:
        if last - first + 1 > MAX_FUNCTION_LINES:
            found.append(f"{rel}:{first}: function {name} has {last - first + 1} lines (at most {MAX_FUNCTION_LINES})")
    return found


def read_allowlist(path):
    if not path.exists():
        return set()
    lines = (line.split("#", 1)[0].strip() for line in path.read_text().splitlines())
    return {line for line in lines if line}


def check(root, allowlist):
    problems, allowed_seen = [], set()
    files = sorted(f for top in TOPS for f in (root / top).glob("**/*")
                   if f.is_file() and (f.suffix in CXX_SUFFIXES or f.suffix == ".py"))
    for path in files:
        rel = path.relative_to(root).as_posix()
        found = violations(path, rel)
        if rel in allowlist:
            if found:
                allowed_seen.add(rel)
            continue
        problems += found
    for rel in sorted(allowlist - allowed_seen):
        problems.append(f"{rel}: named in {ALLOWLIST.name} but within the limits (or missing): "
                        "remove it from the list")
    return problems, len(files)


def self_test():
    """Builds a tree with known violations and checks that exactly those are reported."""
    def body(n):
        return "".join(f"  x += {k};\n" for k in range(n))

    cases = {
        "src/a/Long.cpp": "namespace a {\nint f81(int x)\n{\n" + body(77) + "  return x;\n}\n}\n",
        "src/a/Fine.cpp": ("#include <string>\nnamespace a {\nstruct S {\n  S() : v_{1}, w_(2) {}\n"
                           "  int v_; int w_;\n  int m80() const\n  {\n    int x = 0;\n" + body(75)
                           + "    return x;\n  }\n};\n// int g() {\n"
                           + 'const char *s = "{";\nint h(int x)\n{\n  auto l = [](int y) { return y; };\n'
                           + body(72) + "  return l(x);\n}\n}\n"),
        "include/a/Big.h": "#pragma once\n" + "// line\n" * 600,
        "include/a/Tmpl.h": ("#pragma once\ntemplate <class T>\nclass C : public T {\npublic:\n  auto operator()(int x) "
                             "const noexcept -> int\n  {\n" + body(77) + "    return x;\n  }\n};\n"),
        "scripts/long.py": "def f():\n" + "    x = 1\n" * 80 + "\n\ndef g():\n    return 2\n",
        "benchmark/stale.py": "def ok():\n    return 1\n",
        "apps/allowed.cpp": "int main()\n{\n" + body(90) + "}\n",
    }
    expected = ["src/a/Long.cpp:2: function f81 has 81 lines", "include/a/Big.h: 601 lines",
                "include/a/Tmpl.h:5: function operator() has 81 lines",
                "scripts/long.py:1: function f has 81 lines", "benchmark/stale.py: named in"]
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        for rel, text in cases.items():
            (root / rel).parent.mkdir(parents=True, exist_ok=True)
            (root / rel).write_text(text)
        problems, _ = check(root, {"apps/allowed.cpp", "benchmark/stale.py"})
    for p in problems:
        print(p)
    missing = [e for e in expected if not any(p.startswith(e) for p in problems)]
    # What the scanner sees in the file within the limits: a constructor with brace initialisers,
    # a member of exactly 80 lines, a function whose lambda, string and comment hold braces.
    seen = [(name, last - first + 1) for name, first, last in cxx_functions(cases["src/a/Fine.cpp"])]
    if seen != [("S", 1), ("m80", 80), ("h", 77)]:
        missing.append(f"the functions of src/a/Fine.cpp: {seen}")
    ok = not missing and len(problems) == len(expected)
    print(f"size self-test: {len(problems)} violation(s), expected {len(expected)}"
          + (f", missing {missing}" if missing else "") + (" - ok" if ok else " - FAILED"))
    return 0 if ok else 1


def main():
    if sys.argv[1:2] == ["--self-test"]:
        return self_test()
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
    problems, count = check(root, read_allowlist(ALLOWLIST))
    for p in problems:
        print(p)
    print(f"sizes: {len(problems)} violation(s) in {count} files under {root} "
          f"(functions <= {MAX_FUNCTION_LINES} lines, files <= {MAX_FILE_LINES})")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
