"""Matching a sheet's labels to the design fields: folding (case, umlauts, accents), the unit
written in a label, and a score from shared words and fuzzy similarity (rapidfuzz)."""

from __future__ import annotations

import difflib
import re
import unicodedata
from functools import lru_cache

from rapidfuzz.fuzz import ratio as _rf_ratio

from ..legacy_fields import TARGET_BY_PATH, TARGETS, Target
from ..units import is_unit_text

#: the score from which a label is taken for a field
THRESHOLD = 0.84

_STOP = {"of", "the", "per", "der", "die", "das", "des", "and", "und", "a", "at", "for", "im", "in", "je", "pro"}
_UNIT_IN_LABEL = re.compile(r"(?:\[([^\]]{1,20})\]|\(([^)]{1,20})\))\s*$")
_UNIT_AFTER_COMMA = re.compile(r"(?:,|\s-|:)\s*([^\s,:][^,:]{0,14})\s*$")


@lru_cache(maxsize=65536)
def fold(text: str) -> str:
    """Lower case, umlauts spelt out, accents and punctuation gone: ``"Gurtbreite B [mm]"`` -> ``"gurtbreite b mm"``."""
    t = str(text).strip().lower()
    for a, b in (("ä", "ae"), ("ö", "oe"), ("ü", "ue"), ("ß", "ss")):
        t = t.replace(a, b)
    t = unicodedata.normalize("NFKD", t).encode("ascii", "ignore").decode()
    t = re.sub(r"[^a-z0-9]+", " ", t)
    return t.strip()


def label_unit(text: str) -> tuple[str, str | None]:
    """Split a label into (label, unit written in it): ``"Belt width (in)"`` -> ``("Belt width", "in")``."""
    t = str(text).strip().rstrip(":").strip()
    m = _UNIT_IN_LABEL.search(t)
    if m:
        unit = (m.group(1) or m.group(2)).strip()
        if is_unit_text(unit):
            return t[:m.start()].strip(), unit
        if unit.upper() in ("F", "C") and "temp" in t.lower():
            return t[:m.start()].strip(), "deg" + unit.upper()
    m = _UNIT_AFTER_COMMA.search(t)
    if m and is_unit_text(m.group(1)):
        return t[:m.start()].strip(), m.group(1).strip()
    m = re.search(r"\s+in\s+(\S+)\s*$", t)
    if m and is_unit_text(m.group(1)):
        return t[:m.start()].strip(), m.group(1)
    words = t.split()
    if len(words) >= 2 and words[-1].lower() in _UNIT_WORDS:
        return " ".join(words[:-1]), words[-1]
    return t, None


#: unit words a label may end with, unbracketed ("Motor hp", "Capacity tph")
_UNIT_WORDS = {"hp", "kw", "fpm", "stph", "tph", "mtph", "piw", "rpm", "mm", "kn", "kg", "lbs", "lb", "m/s",
               "t/h", "kn/m", "n/mm", "kg/m", "lb/ft", "pcf"}


@lru_cache(maxsize=65536)
def _tokens(text: str) -> tuple[str, ...]:
    return tuple(w for w in fold(text).split() if w not in _STOP)


def _ratio_difflib(a: str, b: str, cutoff: float) -> float:
    """difflib's Ratcliff/Obershelp similarity 2M/T (0 when it cannot reach ``cutoff``)."""
    m = difflib.SequenceMatcher(None, a, b)
    if m.real_quick_ratio() < cutoff or m.quick_ratio() < cutoff:
        return 0.0
    return m.ratio()


def _ratio_rapidfuzz(a: str, b: str, cutoff: float) -> float:
    """rapidfuzz's normalised Indel similarity 2 LCS / T (0 below ``cutoff``)."""
    return _rf_ratio(a, b, score_cutoff=cutoff * 100) / 100


#: the string similarity behind the fuzzy label match. Measured on the typos of every synonym, the
#: non-field labels and the legacy samples (benchmarks/bench_legacy_matching.py), both match the same
#: (93.7 % of 1528 typos, the same fields on every sample); rapidfuzz takes half the time: it is used.
MATCHERS = {"difflib": _ratio_difflib, "rapidfuzz": _ratio_rapidfuzz}
_matcher = _ratio_rapidfuzz


def use_matcher(name: str) -> None:
    """Choose the string similarity (``difflib`` or ``rapidfuzz``) and forget cached scores."""
    global _matcher
    _matcher = MATCHERS[name]
    for f in (_similar, score, _tokens):
        f.cache_clear()


@lru_cache(maxsize=262144)
def _similar(a: str, b: str, cutoff: float) -> bool:
    return _matcher(a, b, cutoff) >= cutoff


def _token_in(tok: str, tokens: tuple[str, ...]) -> bool:
    if tok in tokens:
        return True
    if len(tok) >= 5:
        return any(len(t) >= 4 and _similar(tok, t, 0.86) for t in tokens)
    return False


@lru_cache(maxsize=262144)
def score(label: str, synonym: str) -> float:
    """How well a sheet's label matches a synonym, 0 to 1 (1: the same words).

    >>> score("Belt width B", "belt width") > 0.9, score("Belt widht", "belt width") > 0.84
    (True, True)
    >>> score("Tail pulley diameter", "drive pulley diameter") < 0.84
    True
    """
    lt, st = _tokens(label), _tokens(synonym)
    if not lt or not st:
        return 0.0
    if lt == st:
        return 1.0
    if len(st) == 1 and len(st[0]) <= 2:  # a symbol ("f", "C"): only a label that is just the symbol
        return 0.0
    if all(_token_in(t, lt) for t in st):
        extra = len(lt) - len(st)
        return max(0.0, 0.97 - 0.04 * extra)
    a, b = " ".join(lt), " ".join(st)
    return _matcher(a, b, THRESHOLD / 0.95) * 0.95  # 0 when it cannot reach the threshold


def allowed(target: Target, label: str) -> bool:
    """Whether ``label`` may name ``target``: it holds a required word (if any) and no excluded one."""
    f = " " + fold(label) + " "
    if target.exclude and any(" " + w in f or fold(w) in f.split() for w in target.exclude):
        return False
    if target.require and not any(fold(w) in f for w in target.require):
        return False
    return True


def label_score(target: Target, text: str) -> float:
    """How well the label ``text`` names ``target``: the best :func:`score` over its synonyms, of the
    label without and with the unit written in it; 0 when :func:`allowed` says it may not."""
    lab = label_unit(text)[0]
    if not allowed(target, lab):
        return 0.0
    return max(max(score(lab, syn), score(text, syn)) for syn in target.synonyms)


def best_score(text: str, words) -> float:
    """The best :func:`score` of a table header (its unit left out) against ``words``."""
    lab = label_unit(text)[0]
    return max(score(lab, w) for w in words)


def field_label(text: str, path: str | None = None) -> bool:
    """Whether ``text`` reads as the label of a design field (of ``path``, when given)."""
    return any(label_score(t, text) >= THRESHOLD for t in ([TARGET_BY_PATH[path]] if path else TARGETS))
