"""Training and test data: our labelled instructions (data/instructions.jsonl) and the public NL-to-LTL sets."""

from clarinav.datasets.instructions import DEFAULT_INSTRUCTIONS, load_instructions
from clarinav.datasets.jsonl import read_jsonl
from clarinav.datasets.public import (
    SET_FOLDERS,
    Pair,
    cache_root,
    datasets_root,
    load_cleanup,
    load_drone,
    read_pairs,
    set_files,
)
from clarinav.datasets.schema import LABELS, Answer, Instruction, Label, Span, instruction_from_dict

__all__ = [
    "DEFAULT_INSTRUCTIONS",
    "LABELS",
    "Answer",
    "Instruction",
    "Label",
    "Pair",
    "SET_FOLDERS",
    "Span",
    "cache_root",
    "datasets_root",
    "instruction_from_dict",
    "load_cleanup",
    "load_drone",
    "load_instructions",
    "read_jsonl",
    "read_pairs",
    "set_files",
]
