/*
 * The robot's firmware on an ATmega2560 at 16 MHz (docs/avr.md): firmware/'s protocol side
 * (zmp_robot.h: the codec, the rules, the authenticated link) on the board's peripherals.
 * Timer3's 100 Hz tick samples the 8 force channels on its interrupt (board_forces.h), so the
 * sample's instant is the tick's; the main loop then gives the UART's bytes to the rules and runs
 * the period on that sample (the SENSOR frame, its MAC); the servo targets become pulses.
 * Between events the CPU sleeps (idle mode: timers and UART run on).
 */
#include "board_clock.h"
#include "board_forces.h"
#include "board_key.h"
#include "board_servos.h"
#include "board_uart.h"
#include "zmp_avr_board.h"
#include "zmp_avr_limits.h" /* generated from the robot description at build time */

#include "zmp_robot.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <util/atomic.h>

#define COMMAND_TIMEOUT_MS 500u

static const int16_t min_targets[ZMP_JOINT_COUNT] = ZMP_AVR_MIN_TARGETS;
static const int16_t max_targets[ZMP_JOINT_COUNT] = ZMP_AVR_MAX_TARGETS;

static zmp_robot robot;
static zmp_avr_sample sample; /* the last tick's, from board_forces */

/* Where the robot's counters live, for a debugger on the board or the harness in simavr: the RAM
 * addresses of robot.auth.stats, robot.decoder.stats and robot.stats (zmp_avr_board.h,
 * ZMP_AVR_COUNTERS_SYMBOL). Read, not sent: the link carries only the protocol, and reading
 * costs the AVR nothing. Nothing here reads it: the link keeps it (-Wl,--undefined). */
const struct {
    const zmp_auth_stats* auth;
    const zmp_decoder_stats* decoder;
    const zmp_robot_stats* robot;
} zmp_avr_counters = {&robot.auth.stats, &robot.decoder.stats, &robot.stats};

static uint16_t board_status(void* context) {
    (void)context;
    return (PINC & (1u << ZMP_AVR_TILT_PIN)) ? ZMP_STATUS_FALLEN : 0u;
}

static void board_sample(void* context, uint16_t forces[ZMP_SENSOR_COUNT],
                         int16_t positions[ZMP_JOINT_COUNT]) {
    (void)context;
    uint8_t i;
    (void)positions; /* hobby servos report no position */
    for (i = 0; i < ZMP_SENSOR_COUNT; ++i) {
        forces[i] = sample.counts[i];
    }
}

static void board_set_targets(void* context, const int16_t targets[ZMP_JOINT_COUNT]) {
    (void)context;
    zmp_avr_servos_set(targets);
}

static void board_hold(void* context) {
    /* The servos cannot say where they are: the pulses stay at the last targets, which the
     * servos hold. */
    (void)context;
}

/* The protocol's lead-in (docs/protocol.md, "Framing": a 0x00 before the first frame after the
 * line opens) again after a silence: the board cannot see a console open the line, and a
 * console that opened it meanwhile hunts for a delimiter, so without it the frame that ends
 * the silence (the answer to its HELLO) would be lost to the hunt. Receivers ignore the empty
 * frame this makes. */
#define LEAD_IN_AFTER_SILENCE_MS 100u

static void board_write(void* context, const uint8_t* bytes, size_t length) {
    static uint32_t last_ms;
    static uint8_t wrote;
    const uint32_t now = zmp_avr_clock_ms();
    (void)context;
    if (wrote && (uint32_t)(now - last_ms) >= LEAD_IN_AFTER_SILENCE_MS) {
        const uint8_t delimiter = 0;
        zmp_avr_uart_write(&delimiter, 1);
    }
    zmp_avr_uart_write(bytes, length);
    wrote = 1;
    last_ms = now;
}

static uint32_t board_clock(void* context) {
    (void)context;
    return zmp_avr_clock_ms();
}

static const char* board_fall_cause(void* context) {
    (void)context;
    return "tilt switch";
}

static void board_random(void* context, uint8_t* bytes, size_t length) {
    (void)context;
    zmp_avr_key_random(bytes, length);
}

static void set_pin(volatile uint8_t* port, uint8_t pin, uint8_t on) {
    if (on) {
        *port |= (uint8_t)(1u << pin);
    } else {
        *port &= (uint8_t) ~(1u << pin);
    }
}

int main(void) {
    static zmp_board board;
    static zmp_robot_config config;
    uint8_t j;
    uint8_t pending_ticks = 0;

    DDRB |= (uint8_t)((1u << ZMP_AVR_WAIT_PIN) | (1u << ZMP_AVR_BUSY_PIN));
    DDRC &= (uint8_t) ~(1u << ZMP_AVR_TILT_PIN);

    config.robot_id = ZMP_AVR_ROBOT_ID;
    config.period_us = ZMP_AVR_TICK_US;
    config.period_step_us = ZMP_AVR_TICK_US;
    config.command_timeout_ms = COMMAND_TIMEOUT_MS;
    config.reports_positions = 0;
    for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
        config.min_target[j] = min_targets[j];
        config.max_target[j] = max_targets[j];
    }
    config.keyed = zmp_avr_key_load(config.key);

    board.status = board_status;
    board.sample = board_sample;
    board.set_targets = board_set_targets;
    board.hold_posture = board_hold;
    board.uart_write = board_write;
    board.clock_ms = board_clock;
    board.fall_cause = board_fall_cause;
    board.random = config.keyed ? board_random : NULL;

    zmp_avr_uart_init();
    zmp_avr_clock_init();
    zmp_avr_forces_init();
    zmp_avr_servos_init(min_targets, max_targets);
    if (zmp_robot_init(&robot, &config, &board) != 0) {
        for (;;) {
            /* a configuration built wrong: stay silent, servos limp */
        }
    }
    set_sleep_mode(SLEEP_MODE_IDLE);
    sei();
    zmp_robot_announce(&robot);

    for (;;) {
        const uint8_t per_period = (uint8_t)(zmp_robot_period_us(&robot) / ZMP_AVR_TICK_US);
        uint8_t bytes[32];
        size_t n;
        pending_ticks = (uint8_t)(pending_ticks + zmp_avr_forces_take(&sample));
        if (zmp_avr_uart_received() || pending_ticks >= per_period) {
            set_pin(&PORTB, ZMP_AVR_BUSY_PIN, 1);
            while ((n = zmp_avr_uart_read(bytes, sizeof bytes)) > 0) {
                zmp_robot_receive(&robot, bytes, n);
            }
            if (pending_ticks >= per_period) {
                /* One period per tick count, on the last tick's sample and with its instant as
                 * the time stamp; a late one does not run twice (a past sample is stale). */
                pending_ticks = 0;
                zmp_robot_period_sampled(&robot, sample.at_ms);
            }
            set_pin(&PORTB, ZMP_AVR_BUSY_PIN, 0);
        }
        /* Lock-step's signal, with interrupts off so that a byte arriving now (its ISR lowers
         * the pin) is not overwritten: the SENSOR frame is all on the line, unanswered, and
         * every byte received so far has been dealt with. */
        cli();
        set_pin(&PORTB, ZMP_AVR_WAIT_PIN,
                (uint8_t)(zmp_robot_awaiting_answer(&robot) && zmp_avr_uart_sent() &&
                          !zmp_avr_uart_received()));
        if (!zmp_avr_uart_received() && !zmp_avr_forces_ready()) {
            sleep_enable();
            sei(); /* the instruction after SEI runs before any interrupt: no wake-up is lost */
            sleep_cpu();
            sleep_disable();
        }
        sei();
    }
}
