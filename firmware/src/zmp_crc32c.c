/* CRC-32C (Castagnoli): docs/protocol.md, "Corruption detection". Chosen over CRC-16 because
 * its Hamming distance at our frame lengths (<= 43 bytes) is 6, so any 5 bit errors in a frame
 * are caught, and the odds of a random corruption passing are 2^-32 instead of 2^-16.
 * A 16-entry table (64 bytes of constant memory) processes a nibble at a time: small enough for
 * a robot board, and fast enough for the console (docs/performance.md). */
#include "zmp_wire.h"

static const uint32_t crc32c_nibble[16] = {0x00000000u, 0x105EC76Fu, 0x20BD8EDEu, 0x30E349B1u,
                                           0x417B1DBCu, 0x5125DAD3u, 0x61C69362u, 0x7198540Du,
                                           0x82F63B78u, 0x92A8FC17u, 0xA24BB5A6u, 0xB21572C9u,
                                           0xC38D26C4u, 0xD3D3E1ABu, 0xE330A81Au, 0xF36E6F75u};

uint32_t zmp_crc32c(const uint8_t* data, size_t length) {
    uint32_t crc = 0xFFFFFFFFu;
    size_t i;
    for (i = 0; i < length; ++i) {
        crc ^= data[i];
        crc = (crc >> 4) ^ crc32c_nibble[crc & 0x0Fu];
        crc = (crc >> 4) ^ crc32c_nibble[crc & 0x0Fu];
    }
    return crc ^ 0xFFFFFFFFu;
}
