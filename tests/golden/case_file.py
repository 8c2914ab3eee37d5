"""Reads and writes the expectation block of a golden case file (see run_case.py).

Values are bytes throughout: the block must reproduce imp's output byte for byte.
"""
import re

INPUT_KEYS = ("args", "stdin", "stdin-quoted")
OUTPUT_KEYS = ("exit", "expect", "expect-quoted", "expect-error", "expect-error-quoted")
DIRECTIVE = re.compile(rb"# (" + b"|".join(k.encode() for k in INPUT_KEYS + OUTPUT_KEYS) + rb"):( |$)")
# Looks like a directive but is none: caught so that a misspelt one does not pass unread.
LOOKS_LIKE_DIRECTIVE = re.compile(rb"# [a-z][a-z-]*:( |$)")

ESCAPES = {b"\\": b"\\", b'"': b'"', b"n": b"\n", b"r": b"\r", b"t": b"\t", b"e": b"\x1b"}
WRITTEN_ESCAPES = {ord(v): b"\\" + k for k, v in ESCAPES.items()}
# A line is written as it is unless it holds a control character other than tab,
# ends in white space (which editors drop), or is not UTF-8.
PLAIN_TEXT = re.compile(r"[^\x00-\x08\x0a-\x1f\x7f-\x9f]*(?<![ \t])")


class CaseError(Exception):
    pass


class Case:
    """A case file split into the part before its block and the block's contents."""

    def __init__(self, path):
        self.path = path
        with open(path, "rb") as f:
            data = f.read()
        lines = data.split(b"\n")
        ends_in_newline = lines[-1] == b""
        if ends_in_newline:
            lines.pop()
        start = _block_start(path, lines, ends_in_newline)
        self.has_block = start < len(lines)
        self.before_block = data[: sum(len(line) + 1 for line in lines[:start])] if self.has_block else data
        self.input_lines = []
        self.args = None
        self.stdin = b""
        self.exit = 0
        self.stdout = b""
        self.stderr = b""
        seen_exit = False
        for number, line in enumerate(lines[start:], start + 1):
            key, value = _split(line)
            where = f"{path}:{number}"
            if key in INPUT_KEYS:
                self.input_lines.append(line)
            if key == "args":
                self.args = (self.args or []) + _words(value, where)
            elif key == "exit":
                if seen_exit or not re.fullmatch(rb"[0-9]+", value):
                    raise CaseError(f"{where}: `# exit:` takes one number, once")
                self.exit, seen_exit = int(value), True
            else:
                stream = {"stdin": "stdin", "expect": "stdout", "expect-error": "stderr"}[key.removesuffix("-quoted")]
                text = _unquote(value, where) if key.endswith("-quoted") else value + b"\n"
                setattr(self, stream, getattr(self, stream) + text)

    def write(self, exit_status, stdout, stderr):
        """Rewrites the block with these results, keeping the script and the inputs."""
        block = list(self.input_lines)
        if exit_status != 0:
            block.append(b"# exit: %d" % exit_status)
        block += block_lines("expect", stdout)
        block += block_lines("expect-error", stderr)
        before = self.before_block
        if block and before and not self.has_block:  # a blank line between script and a new block
            before += b"\n" if before.endswith(b"\n") else b"\n\n"
        with open(self.path, "wb") as f:
            f.write(before + b"".join(line + b"\n" for line in block))


def _block_start(path, lines, ends_in_newline):
    """The index of the block's first line: the directive lines that end the file."""
    if not ends_in_newline and DIRECTIVE.match(lines[-1]):
        raise CaseError(f"{path}:{len(lines)}: end the file with a newline after its block")
    start = len(lines)
    if ends_in_newline:
        while start > 0 and DIRECTIVE.match(lines[start - 1]):
            start -= 1
    for number, line in enumerate(lines[:start], 1):
        if DIRECTIVE.match(line):
            raise CaseError(f"{path}:{number}: expectation line outside the block at the end of the file")
    if start > 0 and LOOKS_LIKE_DIRECTIVE.match(lines[start - 1]):
        raise CaseError(f"{path}:{start}: unknown expectation line {lines[start - 1].decode(errors='replace')!r}")
    return start


def block_lines(key, text):
    """The block lines that spell `text` as the stream `key` (expect, expect-error, stdin)."""
    lines = []
    for line in re.findall(rb"[^\n]*\n|[^\n]+", text):
        body = line.removesuffix(b"\n")
        try:
            plain = line.endswith(b"\n") and PLAIN_TEXT.fullmatch(body.decode("utf-8"))
        except UnicodeDecodeError:
            plain = False
        if plain and body:
            lines.append(f"# {key}: ".encode() + body)
        elif plain:
            lines.append(f"# {key}:".encode())
        else:
            lines.append(f"# {key}-quoted: ".encode() + quote(line))
    return lines


def quote(data):
    """`data` as a double-quoted string with the block's escapes; the rest kept as UTF-8."""
    out = bytearray(b'"')
    text = data.decode("utf-8", errors="surrogateescape")
    for char in text:
        code = ord(char)
        if 0xDC80 <= code <= 0xDCFF:  # a byte that is not UTF-8
            out += b"\\x%02x" % (code - 0xDC00)
        elif code in WRITTEN_ESCAPES:
            out += WRITTEN_ESCAPES[code]
        elif code < 0x20 or 0x7F <= code <= 0x9F:  # controls, C1 ones (two bytes in UTF-8) too
            out += b"".join(b"\\x%02x" % b for b in char.encode("utf-8"))
        else:
            out += char.encode("utf-8")
    return bytes(out + b'"')


def _split(line):
    key, _, value = line[2:].partition(b":")
    return key.decode(), value[1:]


def _unquote(value, where):
    if len(value) < 2 or not value.startswith(b'"') or not value.endswith(b'"'):
        raise CaseError(f'{where}: a quoted value is one "..." string')
    data, end = _read_quoted(value, 0, where)
    if end != len(value):
        raise CaseError(f'{where}: a quoted value is one "..." string')
    return data


def _read_quoted(value, at, where):
    """Decodes the string that opens at value[at]; returns it and the index after it."""
    out = bytearray()
    i = at + 1
    while i < len(value):
        c = value[i : i + 1]
        if c == b'"':
            return bytes(out), i + 1
        if c == b"\\":
            e = value[i + 1 : i + 2]
            if e == b"x" and re.fullmatch(rb"[0-9a-fA-F]{2}", value[i + 2 : i + 4]):
                out.append(int(value[i + 2 : i + 4], 16))
                i += 4
                continue
            if e not in ESCAPES:
                raise CaseError(f"{where}: unknown escape \\{e.decode(errors='replace')} (known: \\\\ \\\" \\n \\r \\t \\e \\xHH)")
            out += ESCAPES[e]
            i += 2
            continue
        out += c
        i += 1
    raise CaseError(f"{where}: unterminated string")


def _words(value, where):
    """Splits `# args:` at spaces; a word that opens with a double quote is a quoted string."""
    words = []
    i = 0
    while i < len(value):
        if value[i : i + 1] == b" ":
            i += 1
            continue
        if value[i : i + 1] == b'"':
            word, i = _read_quoted(value, i, where)
            if i < len(value) and value[i : i + 1] != b" ":
                raise CaseError(f"{where}: a space must follow a quoted word")
        else:
            end = value.find(b" ", i)
            end = len(value) if end < 0 else end
            word = value[i:end]
            if b'"' in word or b"\\" in word:
                raise CaseError(f"{where}: quote the whole word that holds `\"` or `\\`")
            i = end
        words.append(word)
    return words


def args_line(words):
    """The `# args:` line for these words, quoting those that need it."""
    spelt = []
    for word in words:
        try:
            plain = word and re.fullmatch(r"[^\s\"\\\x00-\x1f\x7f-\x9f]+", word.decode("utf-8"))
        except UnicodeDecodeError:
            plain = False
        spelt.append(word if plain else quote(word))
    return b"# args: " + b" ".join(spelt) if spelt else b"# args:"
