"""bench/target/ as package data (codegen.harness.target): the bare-metal Cortex-M4F runtime
for QEMU mps2-an386, its Makefile and the insn_count plugin."""
