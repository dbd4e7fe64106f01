#pragma once
// The files a figure is written as: a PNG that is a drawing (not blank) and an SVG that is
// well-formed XML with an <svg> element (zmpctl experiment figures and sweep's heat map).

#include <QFile>
#include <QImage>
#include <QSet>
#include <QString>
#include <QXmlStreamReader>

namespace zmp::test {

/// More than a handful of colours: something was drawn.
inline bool notBlank(const QString& png) {
    const QImage image(png);
    if (image.isNull()) {
        return false;
    }
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 4) {
        for (int x = 0; x < image.width(); x += 4) {
            colours.insert(image.pixel(x, y));
        }
    }
    return colours.size() > 10;
}

inline bool wellFormedSvg(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return false;
    }
    QXmlStreamReader xml(&f);
    bool svg = false;
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == u"svg") {
            svg = true;
        }
    }
    return svg && !xml.hasError();
}

} // namespace zmp::test
