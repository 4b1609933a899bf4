#pragma once
// A short, fixed-capacity, always NUL-terminated text (a STATUSTEXT carries 50 characters).
#include <cstddef>
#include <cstdint>

namespace imu::fw {

template <size_t Capacity>
class FixedText {
  public:
    FixedText() { text_[0] = '\0'; }

    void clear() {
        length_ = 0;
        text_[0] = '\0';
    }
    FixedText& append(const char* s) {
        while (*s != '\0' && length_ < Capacity) text_[length_++] = *s++;
        text_[length_] = '\0';
        return *this;
    }
    FixedText& appendChar(char c) {
        if (length_ < Capacity) text_[length_++] = c;
        text_[length_] = '\0';
        return *this;
    }
    FixedText& appendHex(uint8_t value) {
        constexpr char kDigits[] = "0123456789ABCDEF";
        append("0x");
        appendChar(kDigits[value >> 4]);
        return appendChar(kDigits[value & 0x0F]);
    }
    FixedText& appendUnsigned(uint32_t value) {
        char digits[10];
        size_t n = 0;
        do {
            digits[n++] = static_cast<char>('0' + value % 10);
            value /= 10;
        } while (value != 0);
        while (n > 0) appendChar(digits[--n]);
        return *this;
    }

    const char* c_str() const { return text_; }
    size_t size() const { return length_; }

  private:
    char text_[Capacity + 1];
    size_t length_{0};
};

}  // namespace imu::fw
