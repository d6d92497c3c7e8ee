"""Convert other people's conveyor calculation sheets into filled design templates.

Legacy sheets (``.xls`` via xlrd, ``.xlsx``/``.xlsm`` via openpyxl) have no fixed layout:
a label in one column and the value in the next, the unit in a third column or inside the
label, several load cases in columns, imperial units, merged cells, protected sheets,
error values. The converter reads every sheet into a grid, finds each design input by its
label (synonyms in English, CEMA and DIN wording, and fuzzy matching), takes the value to
its right and the unit next to it or in the label, converts the unit, and derives the
template's tables (profile, pulleys, drives) from a profile or pulley table when the sheet
has one, or from length, lift and the pulley diameters when it has not.

A mapping file (``--map MAP.toml``) pins what the matching cannot know::

    [labels]    # field -> the label this layout uses
    "belt.width_mm" = "Breite"
    [cells]     # field -> the value cell (and its unit, if the sheet has none)
    "material.capacity_t_h" = { cell = "Input!C5", unit = "stph" }
    [values]    # fixed values for fields the layout lacks (template unit unless given)
    "standard.f" = 0.022
    "belt.modulus_kN_m" = { value = 40000, unit = "kN/m" }

Per file: a filled template (with a *Conversion* sheet) and a report (``.report.txt``);
per batch: ``conversion_summary.xlsx`` and ``.csv``. One bad file never stops the batch;
nothing is overwritten without ``force``.

The modules, in the order a file goes through them: :mod:`.grid` (a workbook read into a
grid of cells), :mod:`.tables` (tables of several conveyors and their orientation),
:mod:`.matching` (labels to fields), :mod:`.values` (a label's value and unit),
:mod:`.profile_pulleys` (the profile and pulley tables), :mod:`.converter` (one conveyor's
fields), :mod:`.design` (the design mapping, what is missing), :mod:`.output` (template,
report, check) and :mod:`.jobs` (a file as a task, the batch and its summary). What they
offer is imported here: ``conveyor_calc.workbook.legacy`` is the one import path.
"""

from .conversion import Conversion, Found
from .converter import Converter, conversions, convert_file, load_map, template_target
from .grid import SUFFIXES, Cell, ConversionError, Grid, read_grid
from .jobs import SUMMARY_COLUMNS, convert_files, convert_job, failed_rows, finish, prepare, tell
from .matching import MATCHERS, THRESHOLD, allowed, field_label, fold, label_score, label_unit, score, use_matcher
from .output import TO_FILL, check_template, report_text, template_cells
from .tables import MultiTable, conveyor_grid, find_multi_tables
from .values import cover_pair

# the names these had when the converter was one module (tests and benchmarks/bench_legacy_matching.py use them)
_allowed, _cover_pair, _field_label = allowed, cover_pair, field_label

__all__ = ["convert_files", "convert_file", "conversions", "convert_job", "check_template", "template_cells",
           "read_grid", "load_map", "report_text", "score", "fold", "label_unit", "Conversion", "Found",
           "ConversionError", "find_multi_tables", "prepare", "finish", "tell", "failed_rows", "Cell", "Grid",
           "Converter", "MultiTable", "conveyor_grid", "template_target", "label_score", "field_label", "allowed",
           "cover_pair", "use_matcher", "MATCHERS", "THRESHOLD", "SUFFIXES", "SUMMARY_COLUMNS", "TO_FILL"]
