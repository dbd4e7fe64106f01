/* UART0 at 115200 baud 8N1 (zmp_avr_board.h), interrupt-driven both ways through ring buffers:
 * the protocol's work never waits for the line unless a whole ring is full. */
#ifndef ZMP_AVR_UART_H
#define ZMP_AVR_UART_H

#include <stddef.h>
#include <stdint.h>

void zmp_avr_uart_init(void);
/* Up to `capacity` bytes received so far; returns how many. */
size_t zmp_avr_uart_read(uint8_t* bytes, size_t capacity);
/* Queues the bytes; waits (interrupts on) while the transmit ring is full: nothing is dropped. */
void zmp_avr_uart_write(const uint8_t* bytes, size_t length);
/* Every byte queued has gone to the line (the last one is in the shift register). */
uint8_t zmp_avr_uart_sent(void);
/* Bytes are waiting to be read. */
uint8_t zmp_avr_uart_received(void);
/* Bytes lost because the receive ring was full (the decoder then sees a broken frame). */
uint16_t zmp_avr_uart_overruns(void);

#endif
