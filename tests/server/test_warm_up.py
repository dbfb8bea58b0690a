"""Start-up prepares a server process for its first requests: the embedder that grounds places by meaning is
loaded, BLAS runs one thread, and the start-up heap is out of the garbage collector's reach. Run in a child
process, because it changes the process it runs in."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from clarinav.language.embedders.minilm import minilm_installed

WORLDS = Path(__file__).resolve().parents[2] / "worlds"
CHILD = """
import gc, json, sys
from pathlib import Path
from threadpoolctl import threadpool_info
from clarinav.language import ground
from clarinav.language.grounding import synonyms
from clarinav.language.embedders.minilm import fixed_blas_threads
from clarinav.server.services import open_services
from clarinav.server.settings import ServerSettings
from clarinav.timing import Phases, recording

services = open_services(ServerSettings(database=sys.argv[1], worlds=Path(sys.argv[2]), durable=False))
built = []   # per-world structures of grounding by meaning that the request itself has to build
unbuilt = synonyms._RegionTexts
synonyms._RegionTexts = lambda world: built.append(world.name) or unbuilt(world)
try:
    with recording(Phases()) as phases:
        ground("go to the illuminated space", services.worlds.get("paper"))
    print(json.dumps({"phases": dict(phases.items()), "built": built, "frozen": gc.get_freeze_count(), "fixed": fixed_blas_threads(),
                      "blas": [info["num_threads"] for info in threadpool_info() if info["user_api"] == "blas"]}))
finally:
    services.close()
"""


@pytest.mark.skipif(not minilm_installed(), reason="the MiniLM model package is not installed")
def test_start_up_loads_what_the_first_unknown_phrase_needs_and_settles_the_process(tmp_path):
    worlds = tmp_path / "worlds"
    worlds.mkdir()
    shutil.copy(WORLDS / "paper.yaml", worlds / "paper.yaml")
    done = subprocess.run([sys.executable, "-c", CHILD, str(tmp_path / "server.sqlite3"), str(worlds)],
                          capture_output=True, text=True, timeout=600, check=False)
    assert done.returncode == 0, done.stderr[-2000:]
    found = json.loads(done.stdout.strip().splitlines()[-1])
    assert "embed.cache" in found["phases"]          # the phrase was compared with the map's names by meaning
    assert "load.minilm" not in found["phases"]      # with the model loaded at start-up, not by this request
    assert found["built"] == []                      # and the map's names embedded at start-up too
    assert found["fixed"] == 1 and found["blas"] and set(found["blas"]) == {1}
    assert found["frozen"] > 10_000
