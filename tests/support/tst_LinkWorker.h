#pragma once
// A Link on a worker thread, as the balance loop runs it: moved there on construction, opened
// there, and closed and brought back to the main thread before the thread stops.

#include "link/Link.h"

#include <QCoreApplication>
#include <QMetaObject>
#include <QThread>

namespace zmp::link::test {

class LinkOnWorker {
public:
    explicit LinkOnWorker(Link& link)
        : link_(link) {
        link_.moveToThread(&worker_);
        worker_.start();
    }

    ~LinkOnWorker() {
        QMetaObject::invokeMethod(
            &link_,
            [this] {
                link_.close();
                link_.moveToThread(QCoreApplication::instance()->thread());
            },
            Qt::BlockingQueuedConnection);
        worker_.quit();
        worker_.wait();
    }

    LinkOnWorker(const LinkOnWorker&) = delete;
    LinkOnWorker& operator=(const LinkOnWorker&) = delete;

    void open() {
        QMetaObject::invokeMethod(&link_, [this] { link_.open(); });
    }

    [[nodiscard]] QThread* thread() { return &worker_; }

private:
    Link& link_;
    QThread worker_;
};

} // namespace zmp::link::test
