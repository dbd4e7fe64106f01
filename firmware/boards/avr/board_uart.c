#include "board_uart.h"

#include "zmp_avr_board.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

/* Powers of two, so that the indices wrap with a mask. The transmit ring holds more than one
 * period's frames (a SENSOR frame and an ERROR, authenticated: 106 bytes). */
#define RX_SIZE 128u
#define TX_SIZE 256u

static volatile uint8_t rx_ring[RX_SIZE];
static volatile uint8_t rx_head; /* written by the ISR */
static uint8_t rx_tail;
static volatile uint16_t rx_overruns;

static volatile uint8_t tx_ring[TX_SIZE];
static uint8_t tx_head;
static volatile uint8_t tx_tail; /* written by the ISR */
static volatile uint8_t tx_count;

ISR(USART0_RX_vect) {
    const uint8_t byte = UDR0;
    const uint8_t next = (uint8_t)((rx_head + 1u) & (RX_SIZE - 1u));
    /* Input in hand: the robot is not waiting (main.c raises the pin again once it is). */
    PORTB &= (uint8_t) ~(1u << ZMP_AVR_WAIT_PIN);
    if (next == rx_tail) {
        ++rx_overruns;
        return;
    }
    rx_ring[rx_head] = byte;
    rx_head = next;
}

ISR(USART0_UDRE_vect) {
    if (tx_count == 0u) {
        UCSR0B &= (uint8_t) ~(1u << UDRIE0);
        return;
    }
    UDR0 = tx_ring[tx_tail];
    tx_tail = (uint8_t)(tx_tail + 1u); /* TX_SIZE is 256: wraps by itself */
    if (--tx_count == 0u) {
        UCSR0B &= (uint8_t) ~(1u << UDRIE0);
    }
}

void zmp_avr_uart_init(void) {
    UCSR0A = (uint8_t)(1u << U2X0);
    UBRR0 = ZMP_AVR_UBRR;
    UCSR0C = (uint8_t)((1u << UCSZ01) | (1u << UCSZ00)); /* 8N1 */
    UCSR0B = (uint8_t)((1u << RXEN0) | (1u << TXEN0) | (1u << RXCIE0));
}

size_t zmp_avr_uart_read(uint8_t* bytes, size_t capacity) {
    size_t n = 0;
    while (n < capacity && rx_tail != rx_head) {
        bytes[n++] = rx_ring[rx_tail];
        rx_tail = (uint8_t)((rx_tail + 1u) & (RX_SIZE - 1u));
    }
    return n;
}

void zmp_avr_uart_write(const uint8_t* bytes, size_t length) {
    size_t i;
    for (i = 0; i < length; ++i) {
        while (tx_count == TX_SIZE - 1u) {
            /* the ISR drains it; interrupts are on in the main loop */
        }
        tx_ring[tx_head] = bytes[i];
        tx_head = (uint8_t)(tx_head + 1u);
        ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
            ++tx_count;
            UCSR0B |= (uint8_t)(1u << UDRIE0);
        }
    }
}

uint8_t zmp_avr_uart_sent(void) {
    return tx_count == 0u;
}

uint8_t zmp_avr_uart_received(void) {
    return rx_tail != rx_head;
}

uint16_t zmp_avr_uart_overruns(void) {
    uint16_t n;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        n = rx_overruns;
    }
    return n;
}
