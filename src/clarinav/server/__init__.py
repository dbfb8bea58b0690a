"""The web app and HTTP API: multi-user sessions over the dialog, SQLite or PostgreSQL storage (docs/server.md).

    from clarinav.server import ServerSettings, create_app
    app = create_app(ServerSettings(database="server.sqlite3", worlds=Path("worlds")))
    # or: clarinav users add alice; clarinav serve --port 8000
"""

from clarinav.server.app import app_from_environment, create_app
from clarinav.server.database import ServerDatabase
from clarinav.server.settings import ServerSettings

__all__ = ["ServerDatabase", "ServerSettings", "app_from_environment", "create_app"]
