"""One module per `clarinav eval` kind; each defines register(subparsers)."""
