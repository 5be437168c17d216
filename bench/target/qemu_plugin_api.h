/*
 * qemu_plugin_api.h - minimal, independently written declarations of the
 * subset of the QEMU TCG plugin API used by insn_count.c.
 *
 * Written from the public API documentation ("QEMU TCG Plugins",
 * docs/devel/tcg-plugins at qemu.org, API reference section).  Only the
 * entry points, types and constants actually used by our plugin are
 * declared here.  All functions are resolved at load time against the
 * symbols exported by the qemu-system-* binary (QEMU dlopen()s the plugin).
 *
 * API level: QEMU 7.2 implements plugin API version 1 (info->version.cur
 * == 1, info->version.min == 0).  Everything used here exists unchanged in
 * API v0/v1.  Newer QEMUs (>= 8.2/9.0) removed or renamed some of the
 * inline-op functions, which we deliberately do not use.
 */
#ifndef BENCH_QEMU_PLUGIN_API_H
#define BENCH_QEMU_PLUGIN_API_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* API version this plugin was written against (QEMU 7.2 -> 1). */
#define BENCH_QEMU_PLUGIN_API_VERSION 1

#if defined(_WIN32) || defined(__CYGWIN__)
#define QEMU_PLUGIN_EXPORT __declspec(dllexport)
#else
#define QEMU_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

/* Unique identifier handed to the plugin at install time. */
typedef uint64_t qemu_plugin_id_t;

/* Information QEMU passes to qemu_plugin_install(). */
typedef struct qemu_info_t {
    const char *target_name;        /* e.g. "arm" */
    struct {
        int min;                    /* oldest API version accepted */
        int cur;                    /* API version implemented */
    } version;
    bool system_emulation;          /* true for qemu-system-* */
    union {
        struct {
            int smp_vcpus;
            int max_vcpus;
        } system;
    };
} qemu_info_t;

/* Opaque handles, valid only during the callback that provides them. */
struct qemu_plugin_tb;
struct qemu_plugin_insn;

/* What a callback may access from the CPU state. */
enum qemu_plugin_cb_flags {
    QEMU_PLUGIN_CB_NO_REGS,
    QEMU_PLUGIN_CB_R_REGS,
    QEMU_PLUGIN_CB_RW_REGS,
};

/* Callback types. */
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index,
                                            void *userdata);
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id,
                                               struct qemu_plugin_tb *tb);

/* Entry point the plugin must export (returns 0 on success). */
QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id,
                                           const qemu_info_t *info,
                                           int argc, char **argv);

/* Provided by QEMU. */
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id,
                                           qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_tb_exec_cb(struct qemu_plugin_tb *tb,
                                          qemu_plugin_vcpu_udata_cb_t cb,
                                          enum qemu_plugin_cb_flags flags,
                                          void *userdata);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn *insn,
                                            qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags,
                                            void *userdata);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
uint64_t qemu_plugin_tb_vaddr(const struct qemu_plugin_tb *tb);
struct qemu_plugin_insn *qemu_plugin_tb_get_insn(const struct qemu_plugin_tb *tb,
                                                 size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn *insn);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id,
                                    qemu_plugin_udata_cb_t cb,
                                    void *userdata);
void qemu_plugin_outs(const char *string);

#ifdef __cplusplus
}
#endif

#endif /* BENCH_QEMU_PLUGIN_API_H */
