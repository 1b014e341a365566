// Keeps kse_grammar a valid library before any grammar exists; no code of its own.
