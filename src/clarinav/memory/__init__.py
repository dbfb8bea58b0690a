"""Per-user preference memory that outlives the process: SQLite on one machine, PostgreSQL for servers.

    from clarinav.memory import open_store
    with open_store() as store:             # --memory / CLARINAV_MEMORY / user data dir
        store.set("alice", "favourite room", ["red_room"], "paper", "I like the red room best")
        store.get("alice", "My favorite room", "paper").regions   # ("red_room",)

See docs/memory.md for the location rules, the schema, the guarantees and how to add migrations.
"""

from clarinav.memory.errors import SchemaError, StoreError
from clarinav.memory.keys import normalise_key
from clarinav.memory.location import ENV_VAR, open_store, resolve_location
from clarinav.memory.model import Preference
from clarinav.memory.store import PreferenceStore

__all__ = ["ENV_VAR", "Preference", "PreferenceStore", "SchemaError", "StoreError", "normalise_key", "open_store",
           "resolve_location"]
