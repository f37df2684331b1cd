#!/usr/bin/python3
"""Two rules of the source tree that tools/check-tree.sh enforces beside its layering table:

  tree_rules.py functions LIMIT FILE...   every function and lambda body of FILEs at most LIMIT
                                          lines, counted brace to brace (both lines included)
  tree_rules.py cycles FILE...            no include cycle between modules, a module being a
                                          header and its .cpp (a/b.h + a/b.cpp): a/b includes c/d
                                          when either file of a/b includes c/d.h

Each problem is one line on stdout, "path:line: ..."; the exit status is 1 when there is any."""
import os
import re
import sys

# A '{' after one of these "( ... )" opens a statement's block, not a function body.
CONTROL = {"if", "for", "while", "switch", "catch", "sizeof", "decltype", "alignof", "return", "defined"}
# Words that may stand between a function's ')' and its '{'.
TRAILING = {"const", "noexcept", "override", "final", "mutable", "try"}


def blank(text):
    """The text with comments and string/char literals blanked (newlines kept), so that braces
    in them do not count."""
    out, i, n = [], 0, len(text)
    keep_newlines = lambda s: re.sub(r"[^\n]", " ", s)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(keep_newlines(text[i:j]))
            i = j
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append('""' + keep_newlines(text[i + 2:j]))
            i = j
        elif c in "\"'":
            if c == "'" and 0 < i < n - 1 and text[i - 1].isalnum() and text[i + 1].isalnum():
                out.append(" ")  # a digit separator, 1'000
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + keep_newlines(text[i + 1:j]) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def opens_function(s, pos):
    """Whether the '{' at s[pos] opens a function or lambda body."""
    k = pos - 1
    while True:
        while k >= 0 and s[k].isspace():
            k -= 1
        if k < 0:
            return False
        m = re.search(r"([A-Za-z_]\w*)$", s[:k + 1])
        if m and m.group(1) in TRAILING:
            k = m.start() - 1
            continue
        break
    if s[k] == "]":  # [&] { ... }
        return True
    if s[k] != ")":
        # A trailing return type: f(...) -> T {
        return re.search(r"\)\s*->\s*[\w:<>,\s&*]+$", s[:k + 1]) is not None
    depth, j = 0, k
    while j >= 0:
        if s[j] == ")":
            depth += 1
        elif s[j] == "(":
            depth -= 1
            if depth == 0:
                break
        j -= 1
    m = re.search(r"([A-Za-z_]\w*)\s*$", s[:max(j, 0)])
    return not (m and m.group(1) in CONTROL)


def long_functions(path, limit):
    """(first line, lines) of each function or lambda in `path` longer than `limit` lines."""
    with open(path, encoding="utf-8", errors="replace") as f:
        s = blank(f.read())
    stack, found = [], []
    for i, c in enumerate(s):
        if c == "{":
            stack.append((i, opens_function(s, i)))
        elif c == "}" and stack:
            start, is_function = stack.pop()
            if is_function:
                first, last = s.count("\n", 0, start) + 1, s.count("\n", 0, i) + 1
                if last - first + 1 > limit:
                    found.append((first, last - first + 1))
    return found


def include_cycles(files):
    """Cycles between modules, each as a list of modules (the first repeated at the end)."""
    module = lambda p: os.path.splitext(p)[0]
    modules = {module(p) for p in files}
    edges = {m: set() for m in modules}
    for p in files:
        with open(p, encoding="utf-8", errors="replace") as f:
            for inc in re.findall(r'^\s*#\s*include\s*"([^"]+)\.h"', f.read(), re.M):
                if inc in modules and inc != module(p):
                    edges[module(p)].add(inc)
    # Tarjan's strongly connected components; each with more than one module holds a cycle.
    index, low, on_stack, stack, out, counter = {}, {}, set(), [], [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(shortest_cycle(sorted(comp)[0], set(comp), edges))

    sys.setrecursionlimit(10000)
    for v in sorted(modules):
        if v not in index:
            visit(v)
    return out


def shortest_cycle(start, comp, edges):
    """A shortest path from start back to itself inside comp (breadth first)."""
    prev, frontier = {start: None}, [start]
    while frontier:
        nxt = []
        for v in frontier:
            for w in sorted(edges[v]):
                if w not in comp:
                    continue
                if w == start:
                    path = [v]  # back to start through prev
                    while prev[path[-1]] is not None:
                        path.append(prev[path[-1]])
                    return path[::-1] + [start]
                if w not in prev:
                    prev[w] = v
                    nxt.append(w)
        frontier = nxt
    return [start, start]


def main(argv):
    if len(argv) < 2 or argv[1] not in ("functions", "cycles"):
        print(__doc__, file=sys.stderr)
        return 2
    problems = 0
    if argv[1] == "functions":
        limit = int(argv[2])
        for p in argv[3:]:
            for line, n in long_functions(p, limit):
                print(f"{p}:{line}: a function of {n} lines (at most {limit}: split it into named stages)")
                problems += 1
    else:
        for cycle in include_cycles(argv[2:]):
            print(f"{cycle[0]}: include cycle {' -> '.join(cycle)} (move the shared part into a module both include)")
            problems += 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
