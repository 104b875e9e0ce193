#include "JsonErrorPath.h"

#include <vector>

namespace isolab::json {

QString pathAtOffset(const QByteArray& text, qsizetype offset) {
    struct Frame {
        bool object = false;
        QString key;
        int index = 0;
        bool expectingKey = false;
    };
    std::vector<Frame> stack;
    for (qsizetype i = 0; i < offset && i < text.size(); ++i) {
        const char c = text[i];
        if (c == '"') {
            QByteArray str;
            for (++i; i < text.size() && text[i] != '"'; ++i) {
                if (text[i] == '\\')
                    ++i;
                if (i < text.size())
                    str += text[i];
            }
            if (!stack.empty() && stack.back().object && stack.back().expectingKey) {
                stack.back().key = QString::fromUtf8(str);
                stack.back().expectingKey = false;
            }
        } else if (c == '{') {
            stack.push_back({true, {}, 0, true});
        } else if (c == '[') {
            stack.push_back({false, {}, 0, false});
        } else if (c == '}' || c == ']') {
            if (!stack.empty())
                stack.pop_back();
        } else if (c == ',' && !stack.empty()) {
            if (stack.back().object) {
                stack.back().expectingKey = true;
                stack.back().key.clear();
            } else {
                ++stack.back().index;
            }
        }
    }
    QString path;
    for (const auto& f : stack) {
        if (f.object) {
            if (f.key.isEmpty())
                break;
            path += (path.isEmpty() ? "" : ".") + f.key;
        } else {
            path += QStringLiteral("[%1]").arg(f.index);
        }
    }
    // Deeply nested input (the parser stops at 1024 levels): keep the message one short line.
    if (path.size() > 120)
        path = path.left(60) + QStringLiteral("...") + path.right(40) +
               QStringLiteral(" (%1 levels deep)").arg(stack.size());
    return path;
}

} // namespace isolab::json
