#include "terminal_text.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace fieldlab::cli {

namespace {

void appendEscape(std::string &out, const char *format, unsigned value)
{
    char buffer[12];
    std::snprintf(buffer, sizeof buffer, format, value);
    out += buffer;
}

/// The code point of a complete sequence, or −1 when it is overlong, a surrogate or past U+10FFFF.
long decode(std::string_view s)
{
    const auto b = [&s](std::size_t i) { return static_cast<unsigned char>(s[i]); };
    long cp = 0;
    long minimum = 0;
    switch (s.size()) {
    case 2: cp = b(0) & 0x1f; minimum = 0x80; break;
    case 3: cp = b(0) & 0x0f; minimum = 0x800; break;
    case 4: cp = b(0) & 0x07; minimum = 0x10000; break;
    default: return -1;
    }
    for (std::size_t i = 1; i < s.size(); ++i)
        cp = (cp << 6) | (b(i) & 0x3f);
    if (cp < minimum || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
        return -1;
    return cp;
}

} // namespace

std::string printable(std::string_view text)
{
    std::stringbuf sink;
    {
        PrintableStreambuf filter(&sink);
        filter.sputn(text.data(), std::streamsize(text.size()));
    }
    return sink.str();
}

PrintableStreambuf::~PrintableStreambuf()
{
    finish();
    sync();
}

void PrintableStreambuf::escapePending()
{
    for (char c : m_pending)
        appendEscape(m_out, "\\x%02x", static_cast<unsigned char>(c));
    m_pending.clear();
    m_expected = 0;
}

void PrintableStreambuf::finish() { escapePending(); }

void PrintableStreambuf::put(unsigned char byte)
{
    if (m_expected > 0) {
        if ((byte & 0xc0) == 0x80) {
            m_pending += char(byte);
            if (--m_expected == 0) {
                const long cp = decode(m_pending);
                if (cp < 0)
                    escapePending();
                else if (cp <= 0x9f) // C1 controls: U+0080 … U+009F
                    appendEscape(m_out, "\\u%04x", unsigned(cp));
                else
                    m_out += m_pending;
                m_pending.clear();
            }
            return;
        }
        escapePending(); // a sequence cut short: its bytes are not text; `byte` starts afresh
    }
    if (byte < 0x80) {
        if (byte == '\n' || byte == '\t' || (byte >= 0x20 && byte != 0x7f))
            m_out += char(byte);
        else
            appendEscape(m_out, "\\x%02x", byte);
        return;
    }
    const int continuation = byte >= 0xc2 && byte <= 0xdf ? 1 : byte >= 0xe0 && byte <= 0xef ? 2
                             : byte >= 0xf0 && byte <= 0xf4 ? 3 : 0;
    if (continuation == 0) {
        appendEscape(m_out, "\\x%02x", byte);
        return;
    }
    m_pending.assign(1, char(byte));
    m_expected = continuation;
}

void PrintableStreambuf::send(std::string_view bytes)
{
    if (m_failed || bytes.empty())
        return;
    errno = 0;
    if (m_target->sputn(bytes.data(), std::streamsize(bytes.size())) != std::streamsize(bytes.size())) {
        m_failed = true;
        m_writeError = errno;
    }
}

std::streambuf::int_type PrintableStreambuf::overflow(int_type c)
{
    if (traits_type::eq_int_type(c, traits_type::eof()))
        return sync() == 0 ? traits_type::not_eof(c) : traits_type::eof();
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
}

std::streamsize PrintableStreambuf::xsputn(const char *s, std::streamsize n)
{
    for (std::streamsize i = 0; i < n; ++i)
        put(static_cast<unsigned char>(s[i]));
    if (m_out.size() >= 4096) {
        send(m_out);
        m_out.clear();
    }
    return m_failed ? 0 : n;
}

int PrintableStreambuf::sync()
{
    send(m_out);
    m_out.clear();
    if (!m_failed) {
        errno = 0;
        if (m_target->pubsync() != 0) {
            m_failed = true;
            m_writeError = errno;
        }
    }
    return m_failed ? -1 : 0;
}

std::streambuf::int_type ClosedStreambuf::overflow(int_type)
{
    errno = EBADF;
    return traits_type::eof();
}

std::streamsize ClosedStreambuf::xsputn(const char *, std::streamsize)
{
    errno = EBADF;
    return 0;
}

std::string describeWriteError(int error)
{
    switch (error) {
    case 0: return "the output stream refused the text";
    case ENOSPC: return "no space left on the device";
    case EBADF: return "standard output is closed";
    case EPIPE: return "the reader closed the pipe";
    case EIO: return "input/output error";
    case EDQUOT: return "the disk quota is exceeded";
    case EFBIG: return "the file is too large";
    default: return std::strerror(error);
    }
}

} // namespace fieldlab::cli
