"""C sources of the adaptive engine (compiled on first use into the cache)."""
