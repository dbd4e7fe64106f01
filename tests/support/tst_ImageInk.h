#pragma once
// What a picture holds, to tell a drawing from a blank one: its colours and the pixels of one
// colour (a curve's pen), every other pixel of every other row.

#include <QImage>
#include <QSet>

namespace zmp::test {

struct Ink {
    int colours = 0; ///< distinct colours seen
    int pen = 0;     ///< pixels of the colour asked for
};

inline Ink inkOf(const QImage& image, QRgb pen) {
    QSet<QRgb> colours;
    Ink ink;
    for (int y = 0; y < image.height(); y += 2) {
        for (int x = 0; x < image.width(); x += 2) {
            const QRgb c = image.pixel(x, y);
            colours.insert(c);
            ink.pen += c == pen ? 1 : 0;
        }
    }
    ink.colours = static_cast<int>(colours.size());
    return ink;
}

} // namespace zmp::test
