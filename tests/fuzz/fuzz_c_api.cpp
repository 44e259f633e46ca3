// libFuzzer harness over the C API (core/include/dpc/dpc.h), with libdpc compiled in and
// ASan + UBSan on (tests/fuzz/run_fuzz.sh builds and runs it).
//
// The input bytes are a program: a fill byte for the fresh storage, then operations, each
// an opcode, a target and its arguments, until the bytes run out:
//   init       a configuration: the paper's, the paper's with fields replaced by arbitrary
//              values, the paper's with its delay, order, mode, limits and gain varied, raw
//              garbage, or NULL;
//   step       x, x_ref, u_ff and u_out, each NULL or an array of arbitrary floats (NaN,
//              Inf, huge, subnormal, raw bit patterns);
//   burst      up to 64 steps with a small oscillating state, to reach k >= h and wrap
//              the histories quickly;
//   switch     dpc_switch_config with a configuration read as for init;
//   reset, telemetry, safe command.
// The target is one of two controller slots, NULL, or a pointer 1..15 bytes off the
// 16-byte boundary. Float arrays are always float-aligned: a misaligned float pointer is
// undefined behaviour in the caller's own C before the library sees it.
//
// Invariants, checked after every call (a violation prints what and where, then aborts):
//   - the status is a dpc_status_t value the call may return, and dpc_status_str names it;
//   - u_out: zeros where the header says so (NULL, misaligned, uninitialized); otherwise
//     finite and within [u_min, u_max] of the configuration the slot runs, and a rejected
//     step returns exactly dpc_safe_command's command;
//   - a call rejected for its arguments, a rejected dpc_init, and the read-only calls leave
//     every byte of the storage as it was; no call writes the bytes behind a misaligned
//     pointer (each slot and that buffer are separate heap blocks, so AddressSanitizer
//     reports any write from one into another);
//   - a step rejected for overflow may write only scratch: the controller before and after
//     it must then take the same next step (status, command and telemetry bit for bit), and
//     afterwards be byte for byte the same;
//   - telemetry reports the last accepted command and the count of accepted steps, all
//     finite; dpc_reset makes the controller byte for byte what dpc_init left (after a
//     switch: what the first reset since it left);
//   - a refused dpc_switch_config leaves every byte as it was; an accepted one keeps the
//     mode, the delay and the sample period, the count of steps and the last command, and
//     the later commands keep to the new configuration's limits.
//
// dpc_step_dropout has dpc_step's contract without x: it runs through the same run_step()
// checks, with DPC_ERR_DROPOUT_LIMIT one more way to be rejected unchanged.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "dpc/dpc.h"

namespace {

// ---- reading the input ----------------------------------------------------------------

/// Front-to-back reader; past the end every read is 0 (so a program simply stops).
class Reader {
public:
    Reader(const std::uint8_t *data, std::size_t size) : data_(data), size_(size) {}
    bool empty() const { return pos_ >= size_; }
    std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
    std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
    std::uint32_t u32() { return static_cast<std::uint32_t>(u16()) | (static_cast<std::uint32_t>(u16()) << 16); }
    void bytes(void *out, std::size_t n) {
        auto *o = static_cast<std::uint8_t *>(out);
        for (std::size_t i = 0; i < n; ++i) o[i] = byte();
    }

    /// An arbitrary float, biased towards the values that break arithmetic.
    float number() {
        static const float special[] = {0.0f,
                                        -0.0f,
                                        1.0f,
                                        -1.0f,
                                        std::numeric_limits<float>::quiet_NaN(),
                                        -std::numeric_limits<float>::quiet_NaN(),
                                        std::numeric_limits<float>::infinity(),
                                        -std::numeric_limits<float>::infinity(),
                                        std::numeric_limits<float>::max(),
                                        -std::numeric_limits<float>::max(),
                                        std::numeric_limits<float>::min(),
                                        std::numeric_limits<float>::denorm_min(),
                                        -std::numeric_limits<float>::denorm_min(),
                                        1e-30f,
                                        1e19f,
                                        1e30f,
                                        3.4e37f,
                                        0.01f,
                                        0.3f};
        const std::uint8_t kind = byte();
        switch (kind % 8) {
            case 0:
            case 1:
                return special[byte() % (sizeof special / sizeof special[0])];
            case 2: {
                const std::uint32_t bits = u32();
                float f = 0.0f;
                std::memcpy(&f, &bits, sizeof f);
                return f;
            }
            case 3:
                return static_cast<float>(static_cast<std::int8_t>(byte())) / 64.0f;  // small
            case 4:
                return static_cast<float>(static_cast<std::int16_t>(u16())) * 1e3f;  // large
            default:
                return static_cast<float>(static_cast<std::int16_t>(u16())) / 1e4f;  // moderate
        }
    }

private:
    const std::uint8_t *data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

// ---- failing loudly ---------------------------------------------------------------------

void print(const char *text) { (void)std::fputs(text, stderr); }
void print(long value) {
    char digits[24] = {};
    std::to_chars(digits, digits + sizeof digits - 1, value);
    print(digits);
}

[[noreturn]] void fail(const char *what, long op, int status) {
    print("dpc fuzz: invariant violated at operation ");
    print(op);
    print(" (status ");
    print(static_cast<long>(status));
    print("): ");
    print(what);
    print("\n");
    std::abort();
}

bool same_bytes(const void *a, const void *b, std::size_t n) { return std::memcmp(a, b, n) == 0; }
bool is_zero3(const float u[3]) {
    const float zero[3] = {0.0f, 0.0f, 0.0f};
    return same_bytes(u, zero, sizeof zero);
}

// ---- the model the harness keeps of each slot ------------------------------------------

constexpr int kSlots = 2;
constexpr int kMaxOps = 4096;
constexpr int kStatusSlots = 64;  ///< statuses are 0 .. -(kStatusSlots - 1)

struct SlotModel {
    bool running = false;      ///< a dpc_init succeeded on this storage
    dpc_config_t config{};     ///< the configuration it runs
    dpc_t after_init{};        ///< the storage right after that init
    bool after_init_known = false;  ///< false after a switch, until the next reset shows the bytes
    std::uint32_t steps = 0;   ///< accepted steps since init or reset
    float last_u[3] = {0, 0, 0};  ///< the last accepted command (zeros before the first)
};

constexpr std::size_t kRawBytes = sizeof(dpc_t) + 16;

struct Harness {
    dpc_t *slot[kSlots] = {new dpc_t, new dpc_t};  ///< separate blocks: ASan's redzones between them
    SlotModel model[kSlots];
    unsigned char *raw = new unsigned char[kRawBytes];  ///< behind the misaligned pointers (16-aligned by new)
    long op = 0;
    long overflow_replays = 0;
    long status_count[kStatusSlots] = {};  ///< how often each status came back (-status), for DPC_FUZZ_VERBOSE
};

/// Which storage a call goes to.
struct Target {
    dpc_t *self;  ///< what the call receives
    int slot;     ///< -1 for NULL or misaligned
};

Target read_target(Harness &h, Reader &in) {
    const std::uint8_t t = in.byte() % 16;
    if (t < 12) return {h.slot[0], 0};
    if (t == 12) return {h.slot[1], 1};
    if (t == 13) return {nullptr, -1};
    const std::size_t offset = 1 + in.byte() % 15;
    return {static_cast<dpc_t *>(static_cast<void *>(h.raw + offset)), -1};
}

/// The bytes a call may not touch, as they were before it: the whole target for the
/// read-only calls, the buffer behind a misaligned pointer for every call given one.
struct Untouched {
    const dpc_t *self;
    std::size_t size;
    unsigned char before[kRawBytes] = {};

    Untouched(const Target &t, bool read_only) : self(t.self), size(t.slot < 0 || read_only ? sizeof(dpc_t) : 0) {
        if (self != nullptr && size != 0) std::memcpy(before, self, size);
    }
    void check(long op, int status) const {
        if (self != nullptr && size != 0 && !same_bytes(before, self, size))
            fail("a call wrote to storage it may not change (misaligned, or read-only call)", op, status);
    }
};

/// The enum's values are exactly those dpc_status_str() has a sentence for (one table).
bool is_status(int s) {
    return s <= 0 && s > -kStatusSlots &&
           std::strcmp(dpc_status_str(static_cast<dpc_status_t>(s)), "unknown status code") != 0;
}

void count_status(Harness &h, int s) {
    if (is_status(s)) ++h.status_count[-s];
}

void check_status_text(dpc_status_t s, long op) {
    const char *text = dpc_status_str(s);
    if (text == nullptr || std::strcmp(text, "unknown status code") == 0) fail("a returned status has no sentence", op, s);
}

/// u_out of a call on a running controller: finite and within the configured limits.
void check_command(const SlotModel &m, const float u[3], long op, int status) {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(u[i])) fail("u_out is not finite", op, status);
        if (!(u[i] >= m.config.u_min[i] && u[i] <= m.config.u_max[i])) fail("u_out is outside [u_min, u_max]", op, status);
    }
}

void check_telemetry_fields(const dpc_telemetry_t &t, long op) {
    const float *fields[] = {t.dhat, t.dpred, t.chi, t.xp, t.u};
    const int sizes[] = {3, 3, 6, 6, 3};
    for (int f = 0; f < 5; ++f)
        for (int i = 0; i < sizes[f]; ++i)
            if (!std::isfinite(fields[f][i])) fail("telemetry holds a non-finite value", op, 0);
}

// ---- operations -------------------------------------------------------------------------

/// One field of the configuration replaced by an arbitrary value (the mode by any int).
void replace_field(Reader &in, dpc_config_t &cfg) {
    const std::uint16_t field = in.u16() % 126;
    if (field == 0) cfg.T = in.number();
    else if (field == 1) cfg.omega0 = in.number();
    else if (field < 38) cfg.A[field - 2] = in.number();
    else if (field < 56) cfg.B[field - 38] = in.number();
    else if (field < 74) cfg.K[field - 56] = in.number();
    else if (field < 92) cfg.L[field - 74] = in.number();
    else if (field < 95) cfg.Md[field - 92] = in.number();
    else if (field < 98) cfg.u_min[field - 95] = in.number();
    else if (field < 101) cfg.u_max[field - 98] = in.number();
    else if (field < 110) cfg.delay_steps = in.u16();
    else if (field < 116) cfg.predictor_order = in.byte();
    else if (field < 119) cfg.filter_pole = in.number();
    else if (field < 122) cfg.max_dropouts = in.u16();
    else {
        const int mode = static_cast<int>(in.u32());
        std::memcpy(&cfg.mode, &mode, sizeof mode);
    }
}

/// A plausible variant of the paper's configuration that runs: another delay, mode,
/// order and gain, and sometimes input limits that bind.
void vary(Reader &in, dpc_config_t &cfg) {
    cfg.delay_steps = static_cast<std::uint16_t>(1 + in.byte() % DPC_MAX_DELAY);
    cfg.mode = static_cast<dpc_mode_t>(in.byte() % 5);
    cfg.predictor_order = static_cast<std::uint8_t>(in.byte() % (DPC_MAX_ORDER + 1));
    cfg.filter_pole = static_cast<float>(in.byte() % 100) / 100.0f;
    cfg.max_dropouts = static_cast<std::uint16_t>(in.byte() % 8);
    const float gain = 1.0f + static_cast<float>(static_cast<std::int8_t>(in.byte())) / 256.0f;
    for (float &k : cfg.K) k *= gain;
    if ((in.byte() & 1) != 0) {
        const float limit[3] = {0.05f, 0.05f, 8.0f};
        for (int i = 0; i < 3; ++i) {
            cfg.u_min[i] = -limit[i] - cfg.Md[i];
            cfg.u_max[i] = limit[i] - cfg.Md[i];
        }
    }
}

/// A configuration: the paper's, mutated, varied, garbage; nullptr for NULL.
const dpc_config_t *read_config(Reader &in, dpc_config_t &cfg) {
    const std::uint8_t kind = in.byte() % 5;
    if (kind == 4) return nullptr;
    if (kind == 3) {
        in.bytes(&cfg, sizeof cfg);  // garbage, enum field included
        return &cfg;
    }
    dpc_config_paper(&cfg);
    if (kind == 1) {
        const int n = 1 + in.byte() % 6;
        for (int i = 0; i < n; ++i) replace_field(in, cfg);
    } else if (kind == 2) {
        vary(in, cfg);
    }
    return &cfg;
}

/// A call that takes a configuration (dpc_init, dpc_switch_config) on target t: the
/// configuration read, the call made, its status checked and counted, and no write behind a
/// misaligned pointer. `before` is the slot as it was.
template <typename Call>
dpc_status_t run_config_call(Harness &h, Reader &in, const Target &t, const char *outside, dpc_config_t &cfg,
                             const dpc_config_t *&c, dpc_t &before, Call call) {
    c = read_config(in, cfg);
    const Untouched others(t, false);
    if (t.slot >= 0) before = *h.slot[t.slot];
    const dpc_status_t s = call(t.self, c);
    if (!is_status(s)) fail(outside, h.op, s);
    count_status(h, s);
    check_status_text(s, h.op);
    others.check(h.op, s);
    return s;
}

void run_init(Harness &h, Reader &in, const Target &t) {
    dpc_config_t cfg;
    const dpc_config_t *c = nullptr;
    dpc_t before;
    const dpc_status_t s = run_config_call(h, in, t, "dpc_init returned a value outside dpc_status_t", cfg, c, before,
                                           [](dpc_t *self, const dpc_config_t *config) { return dpc_init(self, config); });
    if (t.slot < 0) {
        if (s == DPC_OK) fail("dpc_init accepted a NULL or misaligned controller", h.op, s);
        return;
    }
    SlotModel &m = h.model[t.slot];
    if (s != DPC_OK) {
        if (!same_bytes(&before, h.slot[t.slot], sizeof(dpc_t))) fail("a rejected dpc_init changed the storage", h.op, s);
        return;
    }
    m.running = true;
    m.config = *c;
    m.after_init = *h.slot[t.slot];
    m.after_init_known = true;
    m.steps = 0;
    m.last_u[0] = m.last_u[1] = m.last_u[2] = 0.0f;
}

/// A step rejected for overflow changed bytes: only scratch may have. The controllers
/// before and after it must take the same next step, and then be identical.
template <typename Call>
void check_only_scratch_written(Harness &h, const dpc_t &before, const dpc_t &after, Call call) {
    ++h.overflow_replays;
    dpc_t replay_before = before, replay_after = after;
    const float zero[6] = {0, 0, 0, 0, 0, 0};
    float u_b[3], u_a[3];
    const dpc_status_t sb = call(&replay_before, zero, zero, nullptr, u_b);
    const dpc_status_t sa = call(&replay_after, zero, zero, nullptr, u_a);
    dpc_telemetry_t tb, ta;
    (void)dpc_telemetry(&replay_before, &tb);
    (void)dpc_telemetry(&replay_after, &ta);
    if (sb != sa || !same_bytes(u_b, u_a, sizeof u_b) || !same_bytes(&tb, &ta, sizeof tb))
        fail("after an overflow the controller no longer steps as it would have", h.op, DPC_ERR_STEP_OVERFLOW);
    if (sb == DPC_OK && !same_bytes(&replay_before, &replay_after, sizeof(dpc_t)))
        fail("an overflow wrote more than scratch: the state differs after the next step", h.op, DPC_ERR_STEP_OVERFLOW);
}

/// One call of dpc_step's shape. The call itself is passed in, so that a variant with the
/// same contract (dpc_step_dropout) runs through the same checks.
template <typename Call>
dpc_status_t run_step(Harness &h, const Target &t, const float *x, const float *x_ref, const float *u_ff, float *u_out,
                      Call call) {
    const Untouched others(t, false);
    dpc_t before;
    if (t.slot >= 0) before = *h.slot[t.slot];
    const dpc_status_t s = call(t.self, x, x_ref, u_ff, u_out);
    if (!is_status(s)) fail("a step returned a value outside dpc_status_t", h.op, s);
    count_status(h, s);
    check_status_text(s, h.op);
    others.check(h.op, s);
    const bool running = t.slot >= 0 && h.model[t.slot].running;

    if (!running) {  // NULL, misaligned or never initialized: nothing written, zeros out
        if (s == DPC_OK) fail("a step succeeded without a running controller", h.op, s);
        if (t.slot >= 0 && !same_bytes(&before, h.slot[t.slot], sizeof(dpc_t)))
            fail("a step on uninitialized storage changed it", h.op, s);
        if (u_out != nullptr && !is_zero3(u_out)) fail("u_out is not zeros without a running controller", h.op, s);
        return s;
    }
    SlotModel &m = h.model[t.slot];
    dpc_t &self = *h.slot[t.slot];
    if (s == DPC_OK) {
        if (u_out == nullptr || x_ref == nullptr) fail("a step with a NULL argument succeeded", h.op, s);
        check_command(m, u_out, h.op, s);
        m.steps += m.steps != UINT32_MAX ? 1u : 0u;
        std::memcpy(m.last_u, u_out, sizeof m.last_u);
        return s;
    }
    if (u_out != nullptr) {
        float safe[3];
        if (dpc_safe_command(&self, safe) != DPC_OK) fail("dpc_safe_command failed on a running controller", h.op, s);
        if (!same_bytes(safe, u_out, sizeof safe)) fail("a rejected step did not return the safe command", h.op, s);
        check_command(m, u_out, h.op, s);
    }
    if (same_bytes(&before, &self, sizeof(dpc_t))) return s;
    if (s != DPC_ERR_STEP_OVERFLOW) fail("a step rejected for its arguments changed the controller", h.op, s);
    check_only_scratch_written(h, before, self, call);
    return s;
}

dpc_status_t step_call(dpc_t *self, const float *x, const float *x_ref, const float *u_ff, float *u_out) {
    return dpc_step(self, x, x_ref, u_ff, u_out);
}

void run_fuzzed_step(Harness &h, Reader &in, const Target &t) {
    const std::uint8_t flags = in.byte();
    float x[6], x_ref[6], u_ff[3], u_out[3] = {7, 7, 7};
    for (float &v : x) v = in.number();
    for (float &v : x_ref) v = in.number();
    const bool with_ff = (flags & 4) != 0;
    if (with_ff)
        for (float &v : u_ff) v = in.number();
    run_step(h, t, (flags & 1) != 0 ? nullptr : x, (flags & 2) != 0 ? nullptr : x_ref, with_ff ? u_ff : nullptr,
             (flags & 8) != 0 ? nullptr : u_out, step_call);
}

dpc_status_t dropout_call(dpc_t *self, const float * /*x: none this sample*/, const float *x_ref, const float *u_ff,
                          float *u_out) {
    return dpc_step_dropout(self, x_ref, u_ff, u_out);
}

void run_fuzzed_dropout(Harness &h, Reader &in, const Target &t) {
    const std::uint8_t flags = in.byte();
    float x_ref[6], u_ff[3], u_out[3] = {7, 7, 7};
    for (float &v : x_ref) v = in.number();
    const bool with_ff = (flags & 4) != 0;
    if (with_ff)
        for (float &v : u_ff) v = in.number();
    run_step(h, t, nullptr, (flags & 2) != 0 ? nullptr : x_ref, with_ff ? u_ff : nullptr,
             (flags & 8) != 0 ? nullptr : u_out, dropout_call);
}

void run_burst(Harness &h, Reader &in, const Target &t) {
    const int n = 1 + in.byte() % 64;
    const float amplitude = in.number();
    for (int k = 0; k < n; ++k) {
        float x[6], x_ref[6], u_out[3];
        for (int i = 0; i < 6; ++i) {
            x[i] = 0.05f * std::sin(0.1f * static_cast<float>(k + i));
            x_ref[i] = std::isfinite(amplitude) ? amplitude * 1e-3f * static_cast<float>(i) : 0.0f;
        }
        run_step(h, t, x, x_ref, nullptr, u_out, step_call);
        ++h.op;
    }
}

void run_reset(Harness &h, const Target &t) {
    const Untouched others(t, false);
    dpc_t before;
    if (t.slot >= 0) before = *h.slot[t.slot];
    dpc_reset(t.self);
    others.check(h.op, 0);
    if (t.slot < 0) return;
    SlotModel &m = h.model[t.slot];
    if (!m.running) {
        if (!same_bytes(&before, h.slot[t.slot], sizeof(dpc_t))) fail("dpc_reset changed uninitialized storage", h.op, 0);
        return;
    }
    if (!m.after_init_known) {  // reset after a switch: the new configuration's sample 0, from now on
        m.after_init = *h.slot[t.slot];
        m.after_init_known = true;
    }
    if (!same_bytes(&m.after_init, h.slot[t.slot], sizeof(dpc_t)))
        fail("dpc_reset did not return the controller to its state after dpc_init", h.op, 0);
    m.steps = 0;
    m.last_u[0] = m.last_u[1] = m.last_u[2] = 0.0f;
}

void run_telemetry(Harness &h, Reader &in, const Target &t) {
    const bool null_out = (in.byte() & 1) != 0;
    const Untouched all(t, true);
    dpc_telemetry_t out;
    std::memset(&out, 0x5a, sizeof out);
    const dpc_status_t s = dpc_telemetry(t.self, null_out ? nullptr : &out);
    if (!is_status(s)) fail("dpc_telemetry returned a value outside dpc_status_t", h.op, s);
    check_status_text(s, h.op);
    all.check(h.op, s);  // read-only: the target does not change
    const bool running = t.slot >= 0 && h.model[t.slot].running;
    if (null_out) {
        if (s != DPC_ERR_NULL_POINTER) fail("dpc_telemetry with a NULL output did not say so", h.op, s);
        return;
    }
    if (!running) {
        const dpc_telemetry_t zero{};
        if (s == DPC_OK || !same_bytes(&out, &zero, sizeof out)) fail("telemetry without a controller is not zeroed", h.op, s);
        return;
    }
    const SlotModel &m = h.model[t.slot];
    if (s != DPC_OK) fail("dpc_telemetry failed on a running controller", h.op, s);
    check_telemetry_fields(out, h.op);
    if (out.steps != m.steps) fail("telemetry counts other steps than were accepted", h.op, s);
    if (!same_bytes(out.u, m.last_u, sizeof m.last_u)) fail("telemetry reports another command than the last accepted", h.op, s);
}

void run_safe_command(Harness &h, Reader &in, const Target &t) {
    const bool null_out = (in.byte() & 1) != 0;
    const Untouched all(t, true);
    float u[3] = {7, 7, 7};
    const dpc_status_t s = dpc_safe_command(t.self, null_out ? nullptr : u);
    if (!is_status(s)) fail("dpc_safe_command returned a value outside dpc_status_t", h.op, s);
    check_status_text(s, h.op);
    all.check(h.op, s);
    if (null_out) {
        if (s != DPC_ERR_NULL_POINTER) fail("dpc_safe_command with a NULL output did not say so", h.op, s);
        return;
    }
    const bool running = t.slot >= 0 && h.model[t.slot].running;
    if (!running) {
        if (s == DPC_OK || !is_zero3(u)) fail("the safe command without a controller is not zeros", h.op, s);
        return;
    }
    if (s != DPC_OK) fail("dpc_safe_command failed on a running controller", h.op, s);
    check_command(h.model[t.slot], u, h.op, s);
}

void run_switch(Harness &h, Reader &in, const Target &t) {
    dpc_config_t cfg;
    const dpc_config_t *c = nullptr;
    dpc_t before;
    const dpc_status_t s =
        run_config_call(h, in, t, "dpc_switch_config returned a value outside dpc_status_t", cfg, c, before,
                        [](dpc_t *self, const dpc_config_t *config) { return dpc_switch_config(self, config); });
    const bool running = t.slot >= 0 && h.model[t.slot].running;
    if (s != DPC_OK) {
        if (t.slot >= 0 && !same_bytes(&before, h.slot[t.slot], sizeof(dpc_t)))
            fail("a refused dpc_switch_config changed the storage", h.op, s);
        return;
    }
    if (!running) fail("dpc_switch_config succeeded without a running controller", h.op, s);
    SlotModel &m = h.model[t.slot];
    if (c->mode != m.config.mode || c->delay_steps != m.config.delay_steps || !same_bytes(&c->T, &m.config.T, sizeof c->T))
        fail("dpc_switch_config accepted another mode, delay or sample period", h.op, s);
    dpc_telemetry_t tel;
    if (dpc_telemetry(h.slot[t.slot], &tel) != DPC_OK || tel.steps != m.steps || !same_bytes(tel.u, m.last_u, sizeof m.last_u))
        fail("dpc_switch_config changed the count of steps or the last command", h.op, s);
    m.config = *c;
    m.after_init_known = false;
}

enum class Op : std::uint8_t { Init, Step, Burst, Reset, Telemetry, SafeCommand, Dropout, Switch, Count };

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    Reader in(data, size);
    static Harness h;  // allocated once
    const std::uint8_t fill = in.byte();
    for (dpc_t *slot : h.slot) std::memset(static_cast<void *>(slot), fill, sizeof(dpc_t));  // never the init magic
    std::memset(h.raw, fill ^ 0xff, kRawBytes);
    for (SlotModel &m : h.model) m = SlotModel{};
    h.op = 0;
    while (!in.empty() && h.op < kMaxOps) {
        const Op op = static_cast<Op>(in.byte() % static_cast<std::uint8_t>(Op::Count));
        const Target t = read_target(h, in);
        switch (op) {
            case Op::Init: run_init(h, in, t); break;
            case Op::Step: run_fuzzed_step(h, in, t); break;
            case Op::Burst: run_burst(h, in, t); break;
            case Op::Reset: run_reset(h, t); break;
            case Op::Telemetry: run_telemetry(h, in, t); break;
            case Op::SafeCommand: run_safe_command(h, in, t); break;
            case Op::Dropout: run_fuzzed_dropout(h, in, t); break;
            case Op::Switch: run_switch(h, in, t); break;
            case Op::Count: break;
        }
        ++h.op;
    }
#ifdef DPC_FUZZ_VERBOSE  // replaying one input: what its calls of dpc_init and the steps returned
    print("operations ");
    print(h.op);
    print(", overflow replays ");
    print(h.overflow_replays);
    print("; statuses of init, step and switch:");
    for (int i = 0; i < kStatusSlots; ++i) {
        if (h.status_count[i] == 0) continue;
        print(" ");
        print(static_cast<long>(-i));
        print(":");
        print(h.status_count[i]);
    }
    print("\n");
    for (long &c : h.status_count) c = 0;
    h.overflow_replays = 0;
#endif
    return 0;
}
