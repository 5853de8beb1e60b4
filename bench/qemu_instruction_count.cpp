// A QEMU TCG plugin (user mode, one vCPU) that counts the guest
// instructions a program executes and prints the count at exit on stderr:
// "qemu_instructions=N". Debian's qemu 7.2 runs plugins but ships neither a
// counting plugin nor the plugin header, so the few declarations it needs
// of QEMU's C plugin API (version 1, as in 7.2) are written out here.
// Usage: qemu-aarch64 -plugin build/native/bench/libqemu_instruction_count.so PROGRAM ARGS...
// (scripts/bench.sh; docs/benchmarks.md, issue 38).
#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstdio>

extern "C" {

typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t;  /* not read */
struct qemu_plugin_tb;
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb* tb, enum qemu_plugin_op op, void* ptr, uint64_t imm);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);

__attribute__((visibility("default"))) int qemu_plugin_version = 1;  // QEMU_PLUGIN_VERSION of 7.2
}

namespace {

uint64_t executed;  // one vCPU: the inline add needs no lock

// Each translated block adds its instruction count every time it runs.
void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
    (void)id;
    qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &executed, qemu_plugin_tb_n_insns(tb));
}

void report_count(qemu_plugin_id_t id, void* userdata) {
    (void)id;
    (void)userdata;
    std::fprintf(stderr, "qemu_instructions=%" PRIu64 "\n", executed);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc,
                                                                char** argv) {
    (void)info;
    (void)argc;
    (void)argv;
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    qemu_plugin_register_atexit_cb(id, report_count, nullptr);
    return 0;
}
