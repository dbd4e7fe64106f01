/*
 * zmp_robot: the robot's side of the protocol's rules (docs/protocol.md, "The robot's rules"),
 * once, in portable C99 beside the codec: the handshake and its refusals, the period, one SENSOR
 * frame per period, joint commands within the joints' limits, the hold, heartbeat replies, the
 * robot's own command watchdog, the fall report and the budget of error reports.
 *
 * No dynamic allocation, no floating point, no global state: a zmp_robot is a struct the caller
 * owns, and everything it needs of the hardware goes through a small board interface. A board's
 * firmware feeds it the UART's bytes and calls zmp_robot_period() on its period's timer; the
 * simulator (sim/RobotEndpoint) does the same with the physics in between.
 */
#ifndef ZMP_ROBOT_H
#define ZMP_ROBOT_H

#include "zmp_auth.h"
#include "zmp_wire.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ZMP_ROBOT_ERROR_BUDGET 10 /* error reports in any second, at most */
#define ZMP_ROBOT_MAX_PERIOD_US 1000000u

/* What happened, for the operator (zmp_board.event). */
enum zmp_robot_event {
    ZMP_EVENT_CONSOLE_HELLO = 1,   /* value: the period in us the robot now runs at */
    ZMP_EVENT_REFUSED_VERSION = 2, /* value: the console's major version */
    ZMP_EVENT_REFUSED_COUNTS = 8,  /* value: 0 the sensor count differs, 1 the joint count */
    ZMP_EVENT_HOLD_ENGAGED = 3,    /* by the console's HOLD */
    ZMP_EVENT_HOLD_RELEASED = 4,
    ZMP_EVENT_COMMAND_TIMEOUT = 5, /* the watchdog engaged the hold; value: its timeout in ms */
    ZMP_EVENT_FELL = 6,            /* text: the board's fall cause, if it gives one */
    ZMP_EVENT_CONSOLE_ERROR = 7,   /* the console sent an ERROR; value: its code, text: its text */
    ZMP_EVENT_REFUSED_KEY = 9      /* value: 0 the console has no key (this robot needs one),
                                      1 the console has one (this robot has none) */
};

/* The hardware, as the rules need it. `context` is passed back to every call. */
typedef struct zmp_board {
    void* context;
    /* The status bits only the board can know, every period: ZMP_STATUS_FALLEN,
     * ZMP_STATUS_SERVO_FAULT, ZMP_STATUS_SENSOR_FAULT. */
    uint16_t (*status)(void* context);
    /* Samples the 8 force channels (raw ADC counts, protocol order) and, if the board reports
     * them, the 7 servo positions (1e-4 rad); only when a SENSOR frame goes out. */
    void (*sample)(void* context, uint16_t forces[ZMP_SENSOR_COUNT],
                   int16_t positions[ZMP_JOINT_COUNT]);
    /* New servo targets, 1e-4 rad, already within the joints' limits. */
    void (*set_targets)(void* context, const int16_t targets[ZMP_JOINT_COUNT]);
    /* Stop where the servos are and keep that posture. */
    void (*hold_posture)(void* context);
    /* Bytes out of the UART, in order. */
    void (*uart_write)(void* context, const uint8_t* bytes, size_t length);
    /* A millisecond clock (wraps after 2^32 ms). */
    uint32_t (*clock_ms)(void* context);
    /* Optional (NULL): why the robot fell, ASCII, NUL-terminated. */
    const char* (*fall_cause)(void* context);
    /* Optional (NULL): what happened (text may be NULL; text_length bytes, no terminator). */
    void (*event)(void* context, enum zmp_robot_event event, uint32_t value, const char* text,
                  size_t text_length);
    /* Required with a key: `length` unpredictable bytes (the session nonce, once per console
     * HELLO accepted): a hardware generator, or a seeded one the board keeps across boots. */
    void (*random)(void* context, uint8_t* bytes, size_t length);
} zmp_board;

typedef struct zmp_robot_config {
    uint32_t robot_id;       /* in the robot's HELLO */
    uint32_t period_us;      /* the period until a console asks another */
    uint32_t period_step_us; /* a period asked must be a whole number of these (the board's tick) */
    uint32_t command_timeout_ms; /* the watchdog: no valid frame from the console this long */
    uint8_t reports_positions;   /* the board reports its servo positions */
    int16_t min_target[ZMP_JOINT_COUNT]; /* the joints' limits, 1e-4 rad */
    int16_t max_target[ZMP_JOINT_COUNT];
    uint8_t keyed; /* authenticate the link with `key` (docs/protocol.md, "Authentication") */
    uint8_t key[ZMP_MAC_KEY_SIZE];
} zmp_robot_config;

/* Counters wrap modulo 2^32. */
typedef struct zmp_robot_stats {
    uint32_t frames_sent; /* to the UART (the line may still lose them) */
    uint32_t bytes_sent;
    uint32_t sensor_frames;
    uint32_t commands_applied;
    uint32_t commands_ignored; /* under the hold, or before the handshake */
    uint32_t targets_clamped;  /* joint targets brought within the limits */
    uint32_t errors_sent;
    uint32_t errors_suppressed; /* beyond the budget */
} zmp_robot_stats;

typedef struct zmp_robot {
    zmp_robot_config config;
    const zmp_board* board;
    zmp_encoder encoder;
    zmp_decoder decoder;
    zmp_auth auth; /* the encoder's and the decoder's; its stats count the frames rejected */
    zmp_robot_stats stats;
    uint32_t last_console_ms;                  /* the last valid frame from the console */
    uint32_t error_ms[ZMP_ROBOT_ERROR_BUDGET]; /* the last reports' times, a ring */
    uint32_t out_of_range_ms[ZMP_JOINT_COUNT]; /* each joint's last OUT_OF_RANGE report */
    uint8_t errors_logged;                     /* entries of error_ms in use */
    uint8_t error_next;
    uint8_t out_of_range_seen; /* bit j: out_of_range_ms[j] is meaningful */
    uint8_t flags;             /* internal state bits */
    uint16_t last_sensor_seq;
} zmp_robot;

/* `config` is copied; `board` must outlive the robot. Returns 0, or -1 when the configuration
 * cannot run (no period, a period not a whole number of steps or beyond 1 s, limits crossed,
 * a board call missing, a key without a random source). The robot must not move afterwards
 * (its encoder and decoder point into it). Nothing is sent: call zmp_robot_announce() when the
 * robot boots. */
int zmp_robot_init(zmp_robot* robot, const zmp_robot_config* config, const zmp_board* board);

/* The robot's HELLO, unprompted (at boot, when a console opens the line). */
void zmp_robot_announce(zmp_robot* robot);
/* Bytes from the UART, in order. */
void zmp_robot_receive(zmp_robot* robot, const uint8_t* bytes, size_t length);
/* Once per period, on the board's timer: samples the board, reports a fall, runs the watchdog
 * and (once a console said HELLO) sends the SENSOR frame of this sample. */
void zmp_robot_period(zmp_robot* robot);
/* The same for a board that samples on its timer's interrupt and runs the protocol later
 * (firmware/boards/avr): the board's `sample` call returns the sample taken at `sampled_ms` of
 * its clock, the SENSOR frame's time stamp; the watchdog still counts the clock's now. */
void zmp_robot_period_sampled(zmp_robot* robot, uint32_t sampled_ms);

int zmp_robot_streaming(const zmp_robot* robot); /* a console completed the handshake */
int zmp_robot_holding(const zmp_robot* robot);   /* HOLD_ACTIVE */
int zmp_robot_timed_out(const zmp_robot* robot); /* COMMAND_TIMEOUT */
/* Lock-step: the last SENSOR frame has been answered neither by a command naming it nor by a
 * HOLD. */
int zmp_robot_awaiting_answer(const zmp_robot* robot);
uint32_t zmp_robot_period_us(const zmp_robot* robot);
/* The status bits of the robot's side (HOLD_ACTIVE, COMMAND_TIMEOUT). */
uint16_t zmp_robot_status(const zmp_robot* robot);

#ifdef __cplusplus
}
#endif

#endif /* ZMP_ROBOT_H */
