#!/usr/bin/python3
"""Every repository path the docs, comments and scripts cite must exist; no issue numbers.

    scripts/check_cited_paths.py ROOT

Walks ROOT and reads every text file of the kinds .md .h .cc .cpp .py .sh .cmake .prm .txt
(CMakeLists.txt included) and .ci/run. Skipped: .git, any directory whose name starts with
`build` (build/, build-asan/, ...), results/, and any directory holding a CMakeCache.txt (a build
tree under another name).

A cited path is a token that starts with one of the top-level names core/ dem/ fem/ coupling/
apps/ tests/ meshes/ scripts/ docs/ bench/ .ci/ (so X/CMakeLists.txt too), or is exactly
README.md (the top-level one). Paths are taken from the repository root. Rules:

- the token is letters, digits and `_ . - / * +` plus `{...}` groups; a token preceded by a letter,
  digit, `.`, `/` or `-` is not a repository path: build/apps/pdamp, build-asan/tests/...,
  ../x, https://docs.... name build outputs or other places, and are skipped;
- trailing `.` and `,` (sentence punctuation) are dropped; a `:123` line suffix, quotes,
  brackets and backticks end the token;
- a `{a,b}` set is expanded and every alternative must exist; a `{name}` group without a comma
  is a format placeholder (Python, CMake) and the token is skipped;
- a token with `*` is a glob and must match at least one path;
- a token followed by `<`, `$` or `%` is the prefix of a template
  (docs/speed-accuracy/<part>.json): only its folder part is checked;
- a line holding PASS_REGULAR_EXPRESSION or FAIL_REGULAR_EXPRESSION is a test's expectation on
  a planted tree (its paths are the planted ones, joined by regex `.*`): its paths are skipped;
- a missing token with an upper-case placeholder component (DIR/, FILE.h5, CASE.prm, S.uff) is
  a placeholder, not a path, and is skipped; paths the program writes (results/..., outputs
  under a DIR given on the command line) do not start with a top-level name and are not seen.

Each missing path is reported as `FILE:LINE: cites PATH, which does not exist`; each issue
reference ("issue" followed by a number, with or without `#`, any case) as `FILE:LINE: cites an
issue number`. Prints the count; exits 1 if there is any finding.
"""
import glob
import itertools
import os
import re
import sys

KINDS = ('.md', '.h', '.cc', '.cpp', '.py', '.sh', '.cmake', '.prm', '.txt')
TOP = r'(?:core|dem|fem|coupling|apps|tests|meshes|scripts|docs|bench|\.ci)/'
TOKEN = re.compile(r'(?<![\w./-])(' + TOP + r'(?:[\w.*+/-]|\{[^{}\s]*\})*|README\.md\b)')
ISSUE = re.compile(r'\bissue\s?#?\d+', re.IGNORECASE)
EXPECTATION = re.compile(r'(PASS|FAIL)_REGULAR_EXPRESSION')
PLACEHOLDER = re.compile(r'^[A-Z][A-Z0-9_]*$')


def text_files(root):
    for folder, dirs, files in os.walk(root):
        rel = os.path.relpath(folder, root)
        dirs[:] = sorted(d for d in dirs
                         if d != '.git' and not d.startswith('build')
                         and not (rel == '.' and d == 'results')
                         and not os.path.exists(os.path.join(folder, d, 'CMakeCache.txt')))
        for name in sorted(files):
            path = os.path.normpath(os.path.join(rel, name))
            if name.endswith(KINDS) or path == os.path.join('.ci', 'run'):
                yield path


def expansions(token):
    """The paths a token stands for, or None when it holds a format placeholder."""
    parts = re.split(r'(\{[^{}]*\})', token)
    choices = []
    for part in parts:
        if part.startswith('{'):
            if ',' not in part:
                return None
            choices.append(part[1:-1].split(','))
        else:
            choices.append([part])
    return [''.join(c) for c in itertools.product(*choices)]


def exists(root, path):
    full = os.path.join(root, path)
    return bool(glob.glob(full)) if '*' in path else os.path.exists(full)


def is_placeholder(path):
    for component in path.strip('/').split('/'):
        stem = component.split('.')[0]
        if PLACEHOLDER.match(stem) and stem != 'README':
            return True
    return False


def findings(root, path):
    try:
        with open(os.path.join(root, path), encoding='utf-8') as f:
            lines = f.read().splitlines()
    except (UnicodeDecodeError, OSError):
        return
    for number, line in enumerate(lines, 1):
        expectation = EXPECTATION.search(line)
        for match in ([] if expectation else TOKEN.finditer(line)):
            token = match.group(1).rstrip('.,')
            following = line[match.end():match.end() + 1]
            if following in ('<', '$', '%'):
                token = token[:token.rfind('/') + 1]
            cited = expansions(token)
            if cited is None:
                continue
            for p in cited:
                if not exists(root, p) and not is_placeholder(p):
                    yield f'{path}:{number}: cites {p}, which does not exist'
        if ISSUE.search(line):
            yield f'{path}:{number}: cites an issue number'


def main():
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.exit('usage: check_cited_paths.py ROOT')
    root = sys.argv[1]
    n_files, found = 0, []
    for path in text_files(root):
        n_files += 1
        found.extend(findings(root, path))
    for line in found:
        print(line)
    print(f'{len(found)} finding(s) in {n_files} files checked')
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
