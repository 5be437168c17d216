"""bench/ as package data (codegen.harness): the host and Cortex-M4F benchmark harnesses."""
