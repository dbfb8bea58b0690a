"""Training and test data: our labelled instructions (data/instructions.jsonl) and the public NL-to-LTL sets."""

from clarinav.datasets.instructions import DEFAULT_INSTRUCTIONS, load_instructions
from clarinav.datasets.public import Pair, cache_root, datasets_root, load_cleanup, load_drone, read_pairs
from clarinav.datasets.schema import LABELS, Answer, Instruction, Label, Span, instruction_from_dict

__all__ = [
    "DEFAULT_INSTRUCTIONS",
    "LABELS",
    "Answer",
    "Instruction",
    "Label",
    "Pair",
    "Span",
    "cache_root",
    "datasets_root",
    "instruction_from_dict",
    "load_cleanup",
    "load_drone",
    "load_instructions",
    "read_pairs",
]
