"""File I/O: declared units, YAML loading with line numbers, schemas, exports."""
