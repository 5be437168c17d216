/*
 * insn_count.c - QEMU TCG plugin: count guest instructions executed inside
 * windows delimited by two marker addresses.
 *
 *   -plugin ./libinsncount.so,start=0xADDR,stop=0xADDR[,out=FILE]
 *           [,wout=FILE][,mode=tb|insn]
 *
 * Semantics (all instrumentation callbacks run *before* the instruction):
 *   - executing the instruction at `start` arms the counter (if it is not
 *     armed already) and increments `windows`; that instruction is counted;
 *   - executing the instruction at `stop` disarms it; that instruction is
 *     NOT counted;
 *   - every instruction executed while armed is counted once (conditional
 *     instructions whose condition fails still count: they were issued).
 * So one window = [first insn of start, first insn of stop).
 *
 * Bit 0 of the addresses is ignored (nm reports Thumb functions with the
 * Thumb bit set; QEMU reports even instruction addresses).
 *
 * At exit one line "insns=<total> windows=<n>" is printed through
 * qemu_plugin_outs() (QEMU's log: visible only with "-d plugin", goes to
 * stderr or to the -D logfile) and, if out=FILE is given, written to FILE.
 * If the counter was still armed at exit, or start/stop were hit out of
 * order, a second line "insn_count: warning: ..." follows.  wout=FILE additionally writes the instruction
 * count of every closed window, one decimal number per line.
 *
 * mode=tb (default): one callback per executed translation block (TB) adds
 * the TB's instruction count when armed; TBs that contain a marker address
 * are instrumented per instruction instead, so window edges are exact.
 * mode=insn: one callback per executed instruction (slower; reference
 * implementation, gives the same numbers unless an exception leaves a TB
 * half-way inside a window, e.g. a fault).
 *
 * cost=FILE,cout=FILE: a cycle estimate per window.  FILE lists one instruction
 * per line, "ADDR SIZE BASE TAKEN LS LIT" (hex address, bytes, cycles when it
 * issues, cycles more when control does not go on to ADDR+SIZE after it (a taken
 * branch's refill), 1 if it is a single load or store that pipelines with a load
 * or store just before it (it then costs BASE-1), 1 if it reads a literal from the
 * code); every instruction is then instrumented one by one, and cout=FILE gets,
 * per closed window, "CYCLES FETCHES": the cycles without wait states and the
 * fetches from a new address (taken transfers and literal loads) that each pay the
 * memory's wait states.  An address not in the table counts 1 cycle and is
 * reported in a warning (unknown=N).
 *
 * Single-vCPU targets only (mps2 boards have one CPU); counters are plain
 * globals.
 *
 * Uses only qemu_plugin_api.h (our own declarations, no glib).
 */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qemu_plugin_api.h"

QEMU_PLUGIN_EXPORT int qemu_plugin_version = BENCH_QEMU_PLUGIN_API_VERSION;

enum count_mode { MODE_TB, MODE_INSN };

static uint64_t start_addr;
static uint64_t stop_addr;
static enum count_mode mode = MODE_TB;
static char *out_path;
static char *wout_path;

static int armed;
static uint64_t total;          /* instructions counted in all windows */
static uint64_t windows;        /* number of windows opened */
static uint64_t window_begin;   /* value of `total` when current window opened */
static uint64_t rearms;         /* start hit while already armed */
static uint64_t stray_stops;    /* stop hit while not armed */

static uint64_t *win_counts;    /* per-window counts, only if wout= given */
static size_t win_len, win_cap;

/* ---- the cycle estimate (cost= / cout=) ------------------------------- */

struct cost {
    uint64_t va;
    uint32_t size, base, taken, ls, lit;
};
static struct cost *costs;      /* sorted by va */
static size_t n_costs;
static struct cost unknown_cost = { 0, 0, 1, 0, 0, 0 };
static uint64_t unknown_insns;  /* executed in a window with no table entry */
static char *cost_path, *cout_path;
static const struct cost *last; /* the instruction executed before, in this window */
static uint64_t cycles, window_cycles_begin, fetches, window_fetches_begin;
static uint64_t *win_cycles, *win_fetches;
static size_t wc_len, wc_cap, wf_len, wf_cap;

static int load_costs(const char *path)
{
    FILE *f = fopen(path, "r");
    unsigned long long va;
    unsigned size, base, taken, ls, lit;
    size_t cap = 0;

    if (!f) {
        return -1;
    }
    while (fscanf(f, "%llx %u %u %u %u %u", &va, &size, &base, &taken, &ls, &lit) == 6) {
        if (n_costs == cap) {
            size_t ncap = cap ? 2 * cap : 4096;
            struct cost *p = realloc(costs, ncap * sizeof(*p));
            if (!p) {
                fclose(f);
                return -1;
            }
            costs = p;
            cap = ncap;
        }
        costs[n_costs].va = (uint64_t)va & ~(uint64_t)1;
        costs[n_costs].size = size;
        costs[n_costs].base = base;
        costs[n_costs].taken = taken;
        costs[n_costs].ls = ls;
        costs[n_costs].lit = lit;
        n_costs++;
    }
    fclose(f);
    return 0;
}

static const struct cost *cost_of(uint64_t va)
{
    size_t lo = 0, hi = n_costs;

    while (lo < hi) {              /* the table is written in address order */
        size_t mid = lo + (hi - lo) / 2;
        if (costs[mid].va < va) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return (lo < n_costs && costs[lo].va == va) ? &costs[lo] : NULL;
}

static void add_cycles(const struct cost *c)
{
    if (last && c->va != last->va + last->size && last->taken) {
        cycles += last->taken;
        fetches++;
    }
    cycles += (c->ls && last && last->ls && c->base > 0) ? c->base - 1 : c->base;
    fetches += c->lit;
    if (c == &unknown_cost) {
        unknown_insns++;
    }
    last = c;
}

static void push_u64(uint64_t **arr, size_t *len, size_t *cap, uint64_t v)
{
    if (*len == *cap) {
        size_t ncap = *cap ? 2 * *cap : 1024;
        uint64_t *p = realloc(*arr, ncap * sizeof(*p));
        if (!p) {
            return;
        }
        *arr = p;
        *cap = ncap;
    }
    (*arr)[(*len)++] = v;
}

static void record_window(uint64_t n)
{
    if (!wout_path) {
        return;
    }
    if (win_len == win_cap) {
        size_t ncap = win_cap ? 2 * win_cap : 1024;
        uint64_t *p = realloc(win_counts, ncap * sizeof(*p));
        if (!p) {
            return; /* out of memory: drop per-window detail */
        }
        win_counts = p;
        win_cap = ncap;
    }
    win_counts[win_len++] = n;
}

/* ---- execution-time callbacks ---------------------------------------- */

static void on_tb_exec(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    if (armed) {
        total += (uint64_t)(uintptr_t)udata;
    }
}

static void on_insn(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    if (armed) {
        total++;
        if (costs) {
            add_cycles(udata ? (const struct cost *)udata : &unknown_cost);
        }
    }
}

static void on_start_insn(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    if (armed) {
        rearms++;
    } else {
        armed = 1;
        windows++;
        window_begin = total;
        window_cycles_begin = cycles;
        window_fetches_begin = fetches;
        last = NULL;
    }
    total++; /* the start instruction itself is counted */
    if (costs) {
        add_cycles(udata ? (const struct cost *)udata : &unknown_cost);
    }
}

static void on_stop_insn(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    (void)udata;
    if (armed) {
        armed = 0;
        record_window(total - window_begin);
        if (costs) {
            if (last && stop_addr != last->va + last->size && last->taken) {
                cycles += last->taken;     /* the branch into the stop marker */
                fetches++;
            }
            push_u64(&win_cycles, &wc_len, &wc_cap, cycles - window_cycles_begin);
            push_u64(&win_fetches, &wf_len, &wf_cap, fetches - window_fetches_begin);
            last = NULL;
        }
    } else {
        stray_stops++;
    }
    /* the stop instruction itself is not counted */
}

/* ---- translation-time callback --------------------------------------- */

static int is_marker(uint64_t vaddr)
{
    vaddr &= ~(uint64_t)1;
    return vaddr == start_addr || vaddr == stop_addr;
}

static void instrument_insn(struct qemu_plugin_insn *insn)
{
    uint64_t va = qemu_plugin_insn_vaddr(insn) & ~(uint64_t)1;
    qemu_plugin_vcpu_udata_cb_t cb = on_insn;

    if (va == start_addr) {
        cb = on_start_insn;
    } else if (va == stop_addr) {
        cb = on_stop_insn;
    }
    qemu_plugin_register_vcpu_insn_exec_cb(insn, cb, QEMU_PLUGIN_CB_NO_REGS,
                                           costs ? (void *)cost_of(va) : NULL);
}

static void on_tb_trans(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    size_t n = qemu_plugin_tb_n_insns(tb);
    size_t i;
    int has_marker = 0;

    (void)id;
    if (n == 0) {
        return;
    }
    if (mode == MODE_TB && !costs) {
        for (i = 0; i < n; i++) {
            if (is_marker(qemu_plugin_insn_vaddr(qemu_plugin_tb_get_insn(tb, i)))) {
                has_marker = 1;
                break;
            }
        }
        if (!has_marker) {
            qemu_plugin_register_vcpu_tb_exec_cb(tb, on_tb_exec,
                                                 QEMU_PLUGIN_CB_NO_REGS,
                                                 (void *)(uintptr_t)n);
            return;
        }
    }
    for (i = 0; i < n; i++) {
        instrument_insn(qemu_plugin_tb_get_insn(tb, i));
    }
}

/* ---- exit ------------------------------------------------------------- */

static void on_exit_cb(qemu_plugin_id_t id, void *udata)
{
    char line[160];
    char warn[256];

    (void)id;
    (void)udata;

    snprintf(line, sizeof(line), "insns=%" PRIu64 " windows=%" PRIu64 "\n",
             total, windows);

    warn[0] = '\0';
    if (armed || rearms || stray_stops || unknown_insns) {
        snprintf(warn, sizeof(warn),
                 "insn_count: warning: armed_at_exit=%d rearms=%" PRIu64
                 " stray_stops=%" PRIu64 " unknown=%" PRIu64 "\n",
                 armed, rearms, stray_stops, unknown_insns);
        qemu_plugin_outs(warn);
    }
    qemu_plugin_outs(line);

    if (out_path) {
        FILE *f = fopen(out_path, "w");
        if (f) {
            fputs(line, f);
            fputs(warn, f); /* empty unless something was odd */
            fclose(f);
        } else {
            snprintf(warn, sizeof(warn), "insn_count: cannot write %s: %s\n",
                     out_path, strerror(errno));
            qemu_plugin_outs(warn);
        }
    }
    if (wout_path) {
        FILE *f = fopen(wout_path, "w");
        if (f) {
            size_t i;
            for (i = 0; i < win_len; i++) {
                fprintf(f, "%" PRIu64 "\n", win_counts[i]);
            }
            fclose(f);
        } else {
            snprintf(warn, sizeof(warn), "insn_count: cannot write %s: %s\n",
                     wout_path, strerror(errno));
            qemu_plugin_outs(warn);
        }
    }
    if (cout_path) {
        FILE *f = fopen(cout_path, "w");
        if (f) {
            size_t i;
            for (i = 0; i < wc_len && i < wf_len; i++) {
                fprintf(f, "%" PRIu64 " %" PRIu64 "\n", win_cycles[i], win_fetches[i]);
            }
            fclose(f);
        } else {
            snprintf(warn, sizeof(warn), "insn_count: cannot write %s: %s\n",
                     cout_path, strerror(errno));
            qemu_plugin_outs(warn);
        }
    }
}

/* ---- install ---------------------------------------------------------- */

static int parse_addr(const char *s, uint64_t *out)
{
    char *end = NULL;
    unsigned long long v;

    if (!s || !*s) {
        return -1;
    }
    errno = 0;
    v = strtoull(s, &end, 0);
    if (errno || !end || *end != '\0') {
        return -1;
    }
    *out = (uint64_t)v & ~(uint64_t)1; /* drop the Thumb bit */
    return 0;
}

static void complain(const char *what, const char *arg)
{
    char msg[512];
    snprintf(msg, sizeof(msg), "insn_count: %s: '%s'\n", what, arg);
    qemu_plugin_outs(msg);
    fputs(msg, stderr);
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id,
                                           const qemu_info_t *info,
                                           int argc, char **argv)
{
    int have_start = 0, have_stop = 0;
    int i;

    if (info && (info->version.cur < BENCH_QEMU_PLUGIN_API_VERSION)) {
        complain("QEMU plugin API too old", info->target_name ? info->target_name : "?");
        return -1;
    }

    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        const char *eq = strchr(a, '=');
        size_t klen;
        const char *val;

        if (!eq) {
            complain("argument without '='", a);
            return -1;
        }
        klen = (size_t)(eq - a);
        val = eq + 1;
        if (klen == 5 && !strncmp(a, "start", 5)) {
            if (parse_addr(val, &start_addr)) {
                complain("bad start address", val);
                return -1;
            }
            have_start = 1;
        } else if (klen == 4 && !strncmp(a, "stop", 4)) {
            if (parse_addr(val, &stop_addr)) {
                complain("bad stop address", val);
                return -1;
            }
            have_stop = 1;
        } else if (klen == 3 && !strncmp(a, "out", 3)) {
            free(out_path);
            out_path = strdup(val);
        } else if (klen == 4 && !strncmp(a, "wout", 4)) {
            free(wout_path);
            wout_path = strdup(val);
        } else if (klen == 4 && !strncmp(a, "cost", 4)) {
            free(cost_path);
            cost_path = strdup(val);
        } else if (klen == 4 && !strncmp(a, "cout", 4)) {
            free(cout_path);
            cout_path = strdup(val);
        } else if (klen == 4 && !strncmp(a, "mode", 4)) {
            if (!strcmp(val, "tb")) {
                mode = MODE_TB;
            } else if (!strcmp(val, "insn")) {
                mode = MODE_INSN;
            } else {
                complain("bad mode (tb|insn)", val);
                return -1;
            }
        } else {
            complain("unknown argument", a);
            return -1;
        }
    }
    if (!have_start || !have_stop) {
        complain("both start= and stop= are required", argc ? argv[0] : "");
        return -1;
    }
    if (start_addr == stop_addr) {
        complain("start and stop must differ", "");
        return -1;
    }
    if (cost_path && (load_costs(cost_path) || n_costs == 0)) {
        complain("cannot read the cost table", cost_path);
        return -1;
    }

    qemu_plugin_register_vcpu_tb_trans_cb(id, on_tb_trans);
    qemu_plugin_register_atexit_cb(id, on_exit_cb, NULL);
    return 0;
}
