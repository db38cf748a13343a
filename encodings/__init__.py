"""Built-in ASP encodings (package data)."""
