"""Build the manuscript PDF with latexmk and check its log.

:func:`build` runs ``latexmk -pdf`` on ``paper/paper.tex`` with ``TEXINPUTS`` pointing at the
generated snippets, tables and figures, into a build directory, then copies the PDF to its
final path. It fails (UserError, one line) when latexmk is missing, when LaTeX stops, or when
the log reports an undefined reference or citation or a missing file.
Needs TeX Live (Debian: ``apt-get install -y --no-install-recommends latexmk
texlive-latex-base texlive-latex-recommended texlive-latex-extra poppler-utils``).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from ..errors import UserError

APT_LINE = ("apt-get install -y --no-install-recommends latexmk texlive-latex-base "
            "texlive-latex-recommended texlive-latex-extra poppler-utils")

#: log lines that make a build fail
PROBLEMS = (
    re.compile(r"LaTeX Warning: (Reference|Citation) .* undefined"),
    re.compile(r"LaTeX Warning: There were undefined references"),
    re.compile(r"! LaTeX Error: File .* not found"),
    re.compile(r"LaTeX Warning: File .* not found"),
    re.compile(r"Package pdftex\.def Error"),
    re.compile(r"! Undefined control sequence"),
)


def log_problems(log_text: str) -> list[str]:
    """Lines of a LaTeX log that report undefined references, missing files or errors."""
    return [line.strip() for line in log_text.splitlines() if any(p.search(line) for p in PROBLEMS)]


def caption_starts(tex_text: str, n_words: int = 4) -> list[str]:
    """The first ``n_words`` plain words of every ``\\caption{...}`` of a LaTeX source, up to
    its first math, command, dash or tie: what ``pdftotext`` must find in the PDF."""
    out = []
    for m in re.finditer(r"\\caption(?:\[[^\]]*\])?\{", tex_text):
        depth, i = 1, m.end()
        while depth and i < len(tex_text):
            depth += {"{": 1, "}": -1}.get(tex_text[i], 0)
            i += 1
        text = re.split(r"\$|\\|--|~", tex_text[m.end():i - 1])[0]
        words = re.findall(r"[A-Za-z][A-Za-z'-]*", text)
        out.append(" ".join(words[:n_words]))
    return out


def normalise_pdf_text(text: str) -> str:
    """pdftotext output with ligatures expanded, hyphenation at line ends undone and
    whitespace collapsed."""
    import unicodedata

    text = unicodedata.normalize("NFKC", text).replace("-\n", "")
    return " ".join(text.split())


def missing_captions(tex: str, pdf: str) -> list[str]:
    """Caption starts of ``tex`` that ``pdftotext`` does not find in ``pdf``."""
    if shutil.which("pdftotext") is None:
        raise UserError(f"pdftotext not found; install poppler-utils: {APT_LINE}")
    proc = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True,
                          text=True, check=True)
    found = normalise_pdf_text(proc.stdout)
    return [c for c in caption_starts(Path(tex).read_text()) if c not in found]


def build(tex: str, pdf: str, build_dir: str, texinputs: list[str]) -> Path:
    """Compile ``tex`` into ``pdf`` (via ``build_dir``); returns the PDF path."""
    if shutil.which("latexmk") is None:
        raise UserError(f"latexmk not found; install TeX Live first: {APT_LINE}")
    tex_path = Path(tex)
    if not tex_path.is_file():
        raise UserError(f"manuscript {tex} not found")
    out = Path(build_dir)
    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    env["TEXINPUTS"] = os.pathsep.join([str(Path(p).resolve()) for p in texinputs]
                                       + [str(tex_path.parent.resolve()), ""])
    env.setdefault("SOURCE_DATE_EPOCH", "0")
    env["FORCE_SOURCE_DATE"] = "1"
    cmd = ["latexmk", "-pdf", "-interaction=nonstopmode", "-halt-on-error", "-file-line-error",
           f"-outdir={out.resolve()}", str(tex_path.resolve())]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, check=False)
    log = out / (tex_path.stem + ".log")
    log_text = log.read_text(errors="replace") if log.exists() else ""
    problems = log_problems(log_text)
    if proc.returncode != 0 or problems:
        sys.stderr.write(proc.stdout[-4000:] + proc.stderr[-2000:])
        first = problems[0] if problems else f"latexmk exited with status {proc.returncode}"
        raise UserError(f"paper build failed ({first}); see {log}")
    target = Path(pdf)
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(out / (tex_path.stem + ".pdf"), target)
    return target


def main(argv=None) -> int:
    """``python -m polysusp.figures.latex TEX PDF --build-dir D --texinputs A B ...``"""
    ap = argparse.ArgumentParser(prog="python -m polysusp.figures.latex",
                                 description="Build the manuscript PDF with latexmk.")
    ap.add_argument("tex")
    ap.add_argument("pdf")
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--texinputs", nargs="*", default=[])
    ap.add_argument("--check-captions", action="store_true",
                    help="fail unless pdftotext finds the start of every caption in the PDF")
    args = ap.parse_args(argv)
    try:
        build(args.tex, args.pdf, args.build_dir, args.texinputs)
        if args.check_captions:
            lost = missing_captions(args.tex, args.pdf)
            if lost:
                raise UserError(f"captions missing from {args.pdf}: " + "; ".join(lost))
    except UserError as exc:
        print(f"polysusp: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
