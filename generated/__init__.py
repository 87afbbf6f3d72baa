"""The generated code (derive/emit.py writes n*/; never edit by hand): shipped as package data tuvgen.generated."""
