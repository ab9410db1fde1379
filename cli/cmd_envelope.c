/* loadhq envelope — the maximum sustained load factor of a steady level turn
 * at the package's condition and the limit that stops it (issue 11 item 6;
 * the library's lhq_envelope_compute does the work, envelope.h).  Also the
 * binding limit of a trim point that `trim` prints (cli.h). */
#include "verb.h"

#include <math.h>
#include <string.h>

static const char *const env_opts[] = {"--trim", "--compat", "--json", "--format", NULL};

static const char env_help[] =
    "usage: loadhq envelope FILE [--compat none|riemer1984] [--json]\n"
    "\n"
    "The maximum sustained load factor of a steady level turn at the package's flight\n"
    "condition and the limit that stops it: CL_max, alpha_max, the structural load factor\n"
    "and the thrust of the envelope: section, the travel of surface_limits (either turn\n"
    "direction), the alpha range of the derivative tables, or the trim itself.  Each\n"
    "limit's own load factor is listed with the quantity there and the limit it meets\n"
    "(docs/data-format.md, envelope; docs/json.md).\n"
    "  --compat P        riemer1984 solves the trims as the thesis did\n"
    "  --json            machine-readable output (docs/json.md)\n"
    "A limit beyond already at 1 g (CL_max under the 1 g CL, thrust_max under the 1 g\n"
    "drag) means no sustained level flight: said in a sentence, n_max null in JSON\n"
    "(level_flight false), exit status 0.  A package that gives no limit (no envelope:,\n"
    "CL_max, surface_limits: or derivative tables) is said to (limits_given false):\n"
    "n_max is then where the trim stops, or the search cap n = 15.\n"
    "Angles print in degrees, thrust in the package's units (lb | N; --units)."
    "\n  --trim K  nonlinear: the trim of the 6-DOF equations and their numerical\n"
    "           linearization (table aerodynamics always; docs/cli.md); linear: default";

/* The unit of a limit's quantity: its JSON suffix, its text label and the
 * factor from loadhq's units. */
typedef struct {
    char suffix[16], label[16];
    double scale;
} unit;

static unit bit_unit(unsigned bit)
{
    if (bit == LHQ_BEYOND_THRUST) { /* lb | N: the display units (--units) */
        unit u = {.scale = cli_u(LHQ_Q_FORCE, 1.0)};
        snprintf(u.suffix, sizeof u.suffix, "_%s", lhq_unit_suffix(cli_units(), LHQ_Q_FORCE));
        snprintf(u.label, sizeof u.label, " %s", cli_ulabel(LHQ_Q_FORCE));
        return u;
    }
    if (bit == LHQ_BEYOND_CL_MAX || bit == LHQ_BEYOND_LOAD)
        return (unit){"", "", 1.0};
    return (unit){"_deg", " deg", 1.0 / LHQ_DEG};
}

static unit env_unit(int id)
{
    static const unsigned bits[LHQ_ENV_COUNT] = {
        LHQ_BEYOND_CL_MAX, LHQ_BEYOND_ALPHA_MAX, LHQ_BEYOND_LOAD, LHQ_BEYOND_THRUST,
        LHQ_BEYOND_DE, LHQ_BEYOND_DR, LHQ_BEYOND_DA, LHQ_BEYOND_TABLES, LHQ_BEYOND_LOAD};
    return bit_unit(bits[id]);
}

static void knum_u(jout *j, const char *k, const unit *u, double v)
{
    char key[48];
    snprintf(key, sizeof key, "%s%s", k, u->suffix);
    j_knum(j, key, cli_nz(v * u->scale));
}

void cli_binding_json(jout *j, const lhq_aircraft *ac, const lhq_trim *t)
{
    lhq_trim_binding b;
    j_key(j, "binding_limit");
    if (!lhq_trim_binding_limit(ac, t, &b)) {
        j_num(j, NAN); /* null: the package gives no limit */
        return;
    }
    const unit u = bit_unit(b.bit);
    j_obj(j);
    j_kstr(j, "name", lhq_trim_limit_name(b.bit));
    knum_u(j, "value", &u, b.value);
    knum_u(j, "limit", &u, b.limit);
    knum_u(j, "margin", &u, b.margin);
    j_knum(j, "margin_fraction", b.fraction);
    j_end(j);
}

void cli_binding_text(const lhq_aircraft *ac, const lhq_trim *t)
{
    lhq_trim_binding b;
    if (!lhq_trim_binding_limit(ac, t, &b))
        return;
    const unit u = bit_unit(b.bit);
    printf("BINDING LIMIT at n = %g: %s: %.4g%s of the limit %.4g%s, margin %.4g%s (%.1f %%)\n",
           t->n, lhq_trim_limit_name(b.bit), cli_nz(b.value * u.scale), u.label,
           cli_nz(b.limit * u.scale), u.label, cli_nz(b.margin * u.scale), u.label,
           cli_nz(100.0 * b.fraction));
}

static int env_check(cli_ctx *c)
{
    if (!cli_format_is(c, "text") && !cli_format_is(c, "json"))
        return cli_usage(c, "--format %s: envelope prints text or json", c->o.format);
    return CLI_OK;
}

static double d(double rad)
{
    return cli_nz(rad / LHQ_DEG);
}

static void env_json(const cli_ctx *c, const lhq_envelope *ev, jout *j)
{
    const lhq_aircraft *ac = c->ac;
    j_start(j, stdout);
    j_obj(j);
    j_kstr(j, "aircraft", ac->name);
    j_kstr(j, "file", c->o.file);
    j_kstr(j, "compat", lhq_compat_name(c->o.compat));
    j_knum(j, "n_max", ev->n_max); /* null: no sustained level flight */
    j_kbool(j, "level_flight", ev->level_flight);
    j_kbool(j, "limits_given", ev->limits_given);
    j_key(j, "binding_limit");
    if (ev->binding >= 0)
        j_str(j, lhq_envelope_limit_name((lhq_env_limit)ev->binding));
    else
        j_num(j, NAN);
    j_knum(j, "n_min", ev->n_min);
    j_kobj(j, "at_n_max");
    const lhq_trim *t = &ev->trim;
    const int ok = ev->trim_valid;
    j_knum(j, "alpha_deg", ok ? d(t->alpha) : NAN);
    j_knum(j, "delta_e_deg", ok ? d(t->de) : NAN);
    j_knum(j, "CL", ok ? t->CL_e : NAN);
    char key[32];
    j_knum(j, cli_ukey(key, sizeof key, "thrust_required", LHQ_Q_FORCE),
           ok ? cli_u(LHQ_Q_FORCE, lhq_trim_thrust_required(ac, t)) : NAN);
    j_knum(j, "phi_stab_deg", ok ? d(t->phi_s) : NAN);
    j_knum(j, "turn_rate_deg_s", ok ? d(t->turn_rate) : NAN);
    j_end(j);
    j_karr(j, "limits");
    for (int id = 0; id < LHQ_ENV_COUNT; id++) {
        const lhq_env_constraint *k = &ev->c[id];
        if (!k->given)
            continue;
        const unit u = env_unit(id);
        j_obj(j);
        j_kstr(j, "name", lhq_envelope_limit_name((lhq_env_limit)id));
        j_kbool(j, "reached", k->reached);
        j_knum(j, "n", k->n);
        if (id == LHQ_ENV_TRIM) {
            j_kstr(j, "reason", k->reached ? ev->trim_stop : "");
        } else {
            knum_u(j, "value", &u, k->value);
            knum_u(j, "limit", &u, k->limit);
        }
        j_end(j);
    }
    j_end(j);
    j_end(j);
}

static void env_text(const cli_ctx *c, const lhq_envelope *ev)
{
    const lhq_aircraft *ac = c->ac;
    printf("%s — envelope of a steady level turn (compat: %s)\n\n", ac->name,
           lhq_compat_name(c->o.compat));
    const char *bind = lhq_envelope_limit_name((lhq_env_limit)ev->binding);
    if (!ev->level_flight && ev->c[ev->binding].n < 1.0) {
        printf("No sustained level flight at this condition: %s is reached at n = %.4f, "
               "below 1 g\n", bind, ev->c[ev->binding].n);
    } else if (!ev->level_flight) {
        const lhq_env_constraint *k = &ev->c[ev->binding];
        const unit u = env_unit(ev->binding);
        printf("No sustained level flight at this condition: %s is beyond its limit already "
               "at 1 g (%.4g%s there, limit %.4g%s)\n", bind, cli_nz(k->value * u.scale),
               u.label, cli_nz(k->limit * u.scale), u.label);
    } else if (!ev->limits_given && ev->binding == LHQ_ENV_TRIM)
        printf("Maximum sustained load factor: n = %.4f: no limit given by the package; the "
               "trim stops at n = %.4f\n", ev->n_max, ev->n_max);
    else if (!ev->limits_given)
        printf("Maximum sustained load factor: no limit given by the package; not limited "
               "below n = %g (LHQ_TRIM_N_MAX)\n", LHQ_TRIM_N_MAX);
    else if (ev->binding >= 0)
        printf("Maximum sustained load factor: n = %.4f, limited by %s\n", ev->n_max, bind);
    else
        printf("Maximum sustained load factor: none of the limits binds below n = %g "
               "(LHQ_TRIM_N_MAX)\n", LHQ_TRIM_N_MAX);
    if (ev->trim_valid) {
        const lhq_trim *t = &ev->trim;
        printf("  at n_max: alpha %.3f deg, delta_e %.3f deg, CL %.4f, bank %.2f deg, "
               "turn rate %.3f deg/s, thrust required %.1f %s\n", d(t->alpha), d(t->de),
               t->CL_e, d(t->phi_s), d(t->turn_rate),
               cli_u(LHQ_Q_FORCE, lhq_trim_thrust_required(ac, t)), cli_ulabel(LHQ_Q_FORCE));
    }
    puts("\n  LIMIT          N AT LIMIT  VALUE THERE      LIMIT");
    for (int id = 0; id < LHQ_ENV_COUNT; id++) {
        const lhq_env_constraint *k = &ev->c[id];
        if (!k->given)
            continue;
        const char *nm = lhq_envelope_limit_name((lhq_env_limit)id);
        if (!k->reached) {
            printf("  %-14s not reached below n = %g\n", nm, LHQ_TRIM_N_MAX);
            continue;
        }
        if (id == LHQ_ENV_TRIM) {
            printf("  %-14s %10.4f  %s\n", nm, k->n, ev->trim_stop);
            continue;
        }
        const unit u = env_unit(id);
        char v[32], l[32];
        snprintf(v, sizeof v, "%.4g%s", cli_nz(k->value * u.scale), u.label);
        snprintf(l, sizeof l, "%.4g%s", cli_nz(k->limit * u.scale), u.label);
        printf("  %-14s %10.4f  %-15s  %s\n", nm, k->n, v, l);
    }
    if (isfinite(ev->n_min))
        printf("\nStructural lower limit n_min = %g (a level turn starts at 1 g: not reached)\n",
               ev->n_min);
}

static int env_run(cli_ctx *c)
{
    lhq_envelope *ev = c->state;
    lhq_error e;
    if (lhq_envelope_compute(c->ac, c->o.compat, ev, &e) != LHQ_OK)
        return cli_fail(&e);
    if (cli_format_is(c, "json")) {
        jout j;
        env_json(c, ev, &j);
        if (j_finish(&j))
            return CLI_EDATA;
    } else {
        env_text(c, ev);
    }
    return CLI_OK;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char env_examples[] =
    "  loadhq envelope data/a7d.yaml\n"
    "  loadhq envelope data/a7d.yaml --weight-lb 30000 --json\n";

static const cli_verb envelope_verb = {
    .name = "envelope",
    .help = env_help,
    .examples = env_examples,
    .options = env_opts,
    .flags = CLI_VERB_AIRCRAFT,
    .state_size = sizeof(lhq_envelope),
    .check = env_check,
    .run = env_run,
};

int cmd_envelope(int argc, char **argv)
{
    return cli_verb_main(&envelope_verb, argc, argv);
}
