# Turns a program's --help text into man(7) roff, so the man pages list exactly the options the
# programs accept. Input conventions (those of imu-sitl, imustation-cli and Qt's parser):
#   "usage: ..." / "Usage: ..."   synopsis (further lines indented by 3+ spaces continue it)
#   "  TERM   description"       an option or command (3+ space indents continue the description)
#   "Heading:"                   skipped (the man page has its own sections)
#   other text                   a paragraph
# -v mode=options keeps only the options/commands; -v mode=names prints only the TERMs (one per
# line); the default mode keeps everything.

function escape(s) {
    gsub(/\\/, "\\e", s)
    gsub(/--/, "\\-\\-", s)
    gsub(/ -/, " \\-", s)
    sub(/^-/, "\\-", s)
    gsub(/  +/, " ", s)
    return s
}

# A roff text line must not start with a control character.
function textline(s) {
    if (s ~ /^[.']/) s = "\\&" s
    return s
}

function placeholder(w) {
    return w ~ /^[A-Z<]/
}

# Options in bold, placeholders (FILE, PORT|auto, <name>) in italics.
function term_roff(t,    n, words, i, out, w) {
    n = split(t, words, / +/)
    out = ""
    for (i = 1; i <= n; i++) {
        w = escape(words[i])
        if (words[i] ~ /^-/) {
            w = words[i]
            gsub(/\\/, "\\e", w)
            gsub(/-/, "\\-", w)
            w = "\\fB" w "\\fR"
        } else if (placeholder(words[i])) w = "\\fI" w "\\fR"
        out = out (i > 1 ? " " : "") w
    }
    return textline(out)
}

function flush() {
    if (kind == "item") {
        if (mode == "names") print term
        else {
            print ".TP"
            print term_roff(term)
            if (text != "") print textline(escape(text))
        }
    } else if (kind == "synopsis" && mode == "") {
        print ".PP"
        print textline("\\fB" escape(text) "\\fR")
    } else if (kind == "para" && mode == "") {
        print ".PP"
        print textline(escape(text))
    }
    kind = ""
    text = ""
    term = ""
}

# "  TERM   description": TERM ends at the first run of 2+ spaces; without one, TERM is the leading
# option words and placeholders ("--folder DIR a new file" -> "--folder DIR").
function start_item(line,    gap, n, words, i) {
    flush()
    kind = "item"
    gap = match(line, /  +/)
    if (gap) {
        term = substr(line, 1, gap - 1)
        text = substr(line, gap + RLENGTH)
        return
    }
    n = split(line, words, / +/)
    term = words[1]
    for (i = 2; i <= n && (words[i] ~ /^-/ || placeholder(words[i])); i++) term = term " " words[i]
    text = ""
    for (; i <= n; i++) text = text (text == "" ? "" : " ") words[i]
}

function append(s) {
    text = text (text == "" ? "" : " ") s
}

{ sub(/\r$/, "") }
/^[ \t]*$/ { flush(); next }
/^[Uu]sage: / { flush(); kind = "synopsis"; text = substr($0, 8); next }
/^  [^ ]/ { start_item(substr($0, 3)); next }
/^   / {
    line = $0
    sub(/^ +/, "", line)
    if (kind == "") kind = "para"
    append(line)
    next
}
/^[A-Za-z][A-Za-z ]*:$/ { flush(); next }
{
    if (kind != "para") { flush(); kind = "para" }
    append($0)
}
END { flush() }
