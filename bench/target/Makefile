# bench/target/Makefile - bare-metal Cortex-M4F runtime for QEMU mps2-an386,
# the insn_count TCG plugin, and an example benchmark.
#
# Run from this directory (make -C bench/target ...).  Paths given in
# APP_SRCS / APP_CFLAGS / BUILD_DIR should be absolute (they are used from here).
# Everything built goes to BUILD_DIR (default ./build): the directory itself is
# only read, so it also works from an installed, read-only package.
#
#   make plugin                      -> $(BUILD_DIR)/libinsncount.so (host shared object)
#   make runtime                     -> the runtime's objects (shared by every ELF of BUILD_DIR:
#                                       built first, apps can then be built side by side)
#   make example                     -> $(BUILD_DIR)/example.elf (EXAMPLE_N iterations)
#   make run-example                 -> run example.elf under QEMU + plugin
#   make APP_SRCS="/abs/a.c /abs/b.c" APP_CFLAGS="-I/abs/inc" app
#                                    -> $(BUILD_DIR)/app.elf
#   make APP_NAME=foo APP_SRCS=... app   (several apps side by side)
#   make run-app ELF=$(BUILD_DIR)/foo.elf -> run any ELF under QEMU + plugin
#   make check-single-precision      -> no __aeabi_d* in the example object
#   make clean
#
# Every ELF = runtime (startup.c semihost.c syscalls.c bench.c) + its own
# sources, linked with mps2_an386.ld and newlib-nano (libc, libm).
# Object files live in $(BUILD_DIR)/<name>/.  A per-build "config.stamp"
# records compiler, flags and source list, so changing APP_CFLAGS or
# EXAMPLE_N rebuilds what depends on it.

# ---- tools --------------------------------------------------------------
CROSS    ?= arm-none-eabi-
CC       := $(CROSS)gcc
NM       := $(CROSS)nm
SIZE     := $(CROSS)size
OBJDUMP  := $(CROSS)objdump
HOSTCC   ?= gcc
QEMU     ?= qemu-system-arm
MACHINE  ?= mps2-an386
PYTHON   ?= python3
TIMEOUT  ?= 120

BUILD_DIR ?= build
PLUGIN    ?= $(BUILD_DIR)/libinsncount.so

# ---- target flags -------------------------------------------------------
# The same values as codegen/toolchain.py (M4F_ARCH, OPT, STD, BITEXACT), which
# passes them explicitly when the benchmark and PIL build here.
ARCH_FLAGS ?= -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
OPT        ?= -O2
C_STD      ?= -std=c99
FP_FLAGS   ?= -ffp-contract=off -fno-fast-math
WARN       ?= -Wall -Wextra -Wdouble-promotion
TARGET_CFLAGS = $(ARCH_FLAGS) $(OPT) $(C_STD) $(FP_FLAGS) -g -ffunction-sections \
                -fdata-sections $(WARN) -I.
LDSCRIPT   ?= mps2_an386.ld
TARGET_LDFLAGS = $(ARCH_FLAGS) -T$(LDSCRIPT) -nostartfiles --specs=nano.specs \
                 -Wl,--gc-sections
TARGET_LDLIBS  = -Wl,--start-group -lm -lc -lnosys -lgcc -Wl,--end-group

# ---- host plugin flags --------------------------------------------------
PLUGIN_CFLAGS ?= -shared -fPIC -O2 -Wall -Wextra

# ---- runtime ------------------------------------------------------------
RT_SRCS := startup.c semihost.c syscalls.c bench.c
RT_HDRS := semihost.h bench.h

# ---- example ------------------------------------------------------------
EXAMPLE_N     ?= 100
EXAMPLE_SRCS  := bench_main_example.c
EXAMPLE_CFLAGS = -DN_ITERS=$(EXAMPLE_N)

# ---- application supplied by the caller ----------------------------------
APP_NAME    ?= app
APP_SRCS    ?=
APP_CFLAGS  ?=
APP_LDFLAGS ?=
APP_LDLIBS  ?=

# ---- run ----------------------------------------------------------------
QEMU_FLAGS ?= -M $(MACHINE) -nographic \
              -semihosting-config enable=on,target=native
PLUGIN_ARGS ?=
ELF ?= $(BUILD_DIR)/$(APP_NAME).elf

.PHONY: all plugin runtime example app run-example run-app count-example \
        check-single-precision clean
.DEFAULT_GOAL := all

all: plugin example

plugin: $(PLUGIN)

$(PLUGIN): insn_count.c qemu_plugin_api.h
	@mkdir -p $(dir $@)
	$(HOSTCC) $(PLUGIN_CFLAGS) -o $@ insn_count.c

# ---- generic "objects + elf" machinery ----------------------------------
# A build called NAME is described by variables NAME_SRCS, NAME_CFLAGS,
# NAME_LDFLAGS, NAME_LDLIBS (referenced by name, so flag values may contain
# commas) and instantiated with $(call ELF_RULE,NAME,output.elf).

# $(call obj_of,name,src) -> object path of src in build "name"
obj_of = $(BUILD_DIR)/$(1)/$(basename $(notdir $(2))).o

# $(1)=name $(2)=source
define OBJ_RULE
$(call obj_of,$(1),$(2)): $(2) $(BUILD_DIR)/$(1)/config.stamp
	@mkdir -p $$(dir $$@)
	$$(CC) $$(TARGET_CFLAGS) $$($(1)_CFLAGS) -MMD -MP -c $$< -o $$@
endef

# config.stamp is rewritten (at parse time) only when its content changes.
# $(1)=name
define STAMP_RULE
$(1)_CONFIG := $$(strip $$(CC) $$(TARGET_CFLAGS) $$($(1)_CFLAGS) | $$($(1)_SRCS) | $$(TARGET_LDFLAGS) $$($(1)_LDFLAGS) $$($(1)_LDLIBS))
ifneq ($$(file <$(BUILD_DIR)/$(1)/config.stamp),$$($(1)_CONFIG))
$$(shell mkdir -p $(BUILD_DIR)/$(1))
$$(file >$(BUILD_DIR)/$(1)/config.stamp,$$($(1)_CONFIG))
endif
$(BUILD_DIR)/$(1)/config.stamp: ;
endef

# $(1)=name $(2)=output elf
define ELF_RULE
ifneq ($$(words $$(sort $$(notdir $$($(1)_SRCS)))),$$(words $$($(1)_SRCS)))
$$(error $(1): source files must have distinct base names: $$($(1)_SRCS))
endif
$$(eval $$(call STAMP_RULE,$(1)))
$$(foreach s,$$($(1)_SRCS),$$(eval $$(call OBJ_RULE,$(1),$$(s))))
$(1)_OBJS := $$(foreach s,$$($(1)_SRCS),$$(call obj_of,$(1),$$(s)))
$(2): $$(RT_OBJS) $$($(1)_OBJS) $$(LDSCRIPT) $(BUILD_DIR)/$(1)/config.stamp
	$$(CC) $$(TARGET_LDFLAGS) $$($(1)_LDFLAGS) \
	    -Wl,-Map=$(BUILD_DIR)/$(1)/$(1).map -o $$@ \
	    $$(RT_OBJS) $$($(1)_OBJS) $$($(1)_LDLIBS) $$(TARGET_LDLIBS)
	$$(SIZE) $$@
endef

# runtime objects (shared by every ELF)
rt_SRCS := $(RT_SRCS)
rt_CFLAGS :=
$(eval $(call STAMP_RULE,rt))
$(foreach s,$(RT_SRCS),$(eval $(call OBJ_RULE,rt,$(s))))
RT_OBJS := $(foreach s,$(RT_SRCS),$(call obj_of,rt,$(s)))
runtime: $(RT_OBJS)

# example
example_SRCS    = $(EXAMPLE_SRCS)
example_CFLAGS  = $(EXAMPLE_CFLAGS)
example_LDFLAGS =
example_LDLIBS  =
$(eval $(call ELF_RULE,example,$(BUILD_DIR)/example.elf))
example: $(BUILD_DIR)/example.elf

# caller's application
ifneq ($(filter rt example,$(APP_NAME)),)
$(error APP_NAME must not be "rt" or "example")
endif
ifneq ($(strip $(APP_SRCS)),)
$(APP_NAME)_SRCS    = $(APP_SRCS)
$(APP_NAME)_CFLAGS  = $(APP_CFLAGS)
$(APP_NAME)_LDFLAGS = $(APP_LDFLAGS)
$(APP_NAME)_LDLIBS  = $(APP_LDLIBS)
$(eval $(call ELF_RULE,$(APP_NAME),$(BUILD_DIR)/$(APP_NAME).elf))
app: $(BUILD_DIR)/$(APP_NAME).elf
else
app $(BUILD_DIR)/$(APP_NAME).elf:
	@echo "set APP_SRCS=\"/abs/path/a.c ...\" (and APP_CFLAGS/APP_NAME)" >&2; exit 2
endif

-include $(wildcard $(BUILD_DIR)/*/*.d)

# ---- running ------------------------------------------------------------
# $(call run_qemu,elf): look up bench_start/bench_stop with nm and run QEMU
# with the plugin; QEMU's exit status (= the program's) is propagated.
# "-d plugin" makes qemu_plugin_outs() text visible (QEMU log -> stderr);
# semihosting console output also goes to stderr in QEMU 7.2.
define run_qemu
	@start=$$($(NM) $(1) | awk '$$3=="bench_start"{print $$1}'); \
	stop=$$($(NM) $(1) | awk '$$3=="bench_stop"{print $$1}'); \
	if [ -z "$$start" ] || [ -z "$$stop" ]; then \
	  echo "bench_start/bench_stop not found in $(1)" >&2; exit 2; fi; \
	echo "markers: bench_start=0x$$start bench_stop=0x$$stop"; \
	echo "+ $(QEMU) $(QEMU_FLAGS) -d plugin -kernel $(1) -plugin $(abspath $(PLUGIN)),start=0x$$start,stop=0x$$stop$(PLUGIN_ARGS)"; \
	timeout --kill-after=5 $(TIMEOUT) $(QEMU) $(QEMU_FLAGS) -d plugin -kernel $(1) \
	  -plugin $(abspath $(PLUGIN)),start=0x$$start,stop=0x$$stop$(PLUGIN_ARGS) </dev/null; \
	rc=$$?; echo "qemu exit status: $$rc"; exit $$rc
endef

run-example: $(PLUGIN) $(BUILD_DIR)/example.elf
	$(call run_qemu,$(BUILD_DIR)/example.elf)

run-app: $(PLUGIN)
	$(call run_qemu,$(ELF))

# Same, through run_count.py (parses the counts, checks one window).
count-example: $(PLUGIN) $(BUILD_DIR)/example.elf
	$(PYTHON) run_count.py --plugin $(PLUGIN) --windows 1 $(BUILD_DIR)/example.elf

# The example object must not call double-precision helpers.
check-single-precision: $(BUILD_DIR)/example.elf
	@if $(NM) -u $(call obj_of,example,bench_main_example.c) | grep -E '__aeabi_d|__aeabi_[fil]2d|__aeabi_d2'; then \
	  echo "FAIL: double-precision helpers referenced" >&2; exit 1; \
	else echo "OK: no __aeabi_d* in $(call obj_of,example,bench_main_example.c)"; fi

clean:
	rm -rf $(BUILD_DIR)
