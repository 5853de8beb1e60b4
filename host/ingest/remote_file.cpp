#include "ingest/remote_file.hpp"

#include <curl/curl.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"
#include "common/text_helpers.hpp"

namespace glidepath {

namespace {

std::string cache_dir() {
    if (const char* dir = std::getenv("GLIDEPATH_CACHE_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/glidepath";
    if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/glidepath";
    return "/tmp/glidepath-cache";
}

// A stable file name for a URL: FNV-1a 64 of it, and its last path segment.
std::string cache_key(const std::string& url) {
    std::uint64_t h = 1469598103934665603ull;
    for (const char c : url) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    std::string tail = url.substr(url.find_last_of('/') + 1);
    tail = tail.substr(0, tail.find_first_of("?#"));
    for (char& c : tail) {
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
    }
    return std::string(hex) + "-" + tail.substr(0, 60);
}

struct Validators {
    std::string url, etag, last_modified;
    long long length = -1;  // the whole body's length, when the server said
};

Validators read_meta(const std::string& path) {
    Validators v;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t space = line.find(' ');
        if (space == std::string::npos) continue;
        const std::string key = line.substr(0, space), value = line.substr(space + 1);
        if (key == "url") v.url = value;
        else if (key == "etag") v.etag = value;
        else if (key == "last_modified") v.last_modified = value;
        else if (key == "length") v.length = std::atoll(value.c_str());
    }
    return v;
}

void write_meta(const std::string& path, const Validators& v) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::trunc);
        out << "url " << v.url << "\netag " << v.etag << "\nlast_modified " << v.last_modified << "\nlength " << v.length << "\n";
        if (!out) throw InputError(path + ": cannot write the cache's record");
    }
    std::filesystem::rename(temporary, path);
}

// What one transfer saw.
struct Transfer {
    std::FILE* body = nullptr;
    long long written = 0;
    Validators seen;
    bool progress = false;
    long status = 0;
    long long resume_from = 0;  // bytes already in the partial file
    std::string meta_path;      // written as soon as a body starts, so an interrupted run can resume
    std::string complete_path;  // a cached copy a new body supersedes
};

std::size_t on_body(char* data, std::size_t size, std::size_t count, void* user) {
    Transfer& t = *static_cast<Transfer*>(user);
    const std::size_t n = size * count;
    if (t.body == nullptr) return n;
    const std::size_t wrote = std::fwrite(data, 1, n, t.body);
    t.written += static_cast<long long>(wrote);
    return wrote;
}

std::size_t on_header(char* data, std::size_t size, std::size_t count, void* user) {
    Transfer& t = *static_cast<Transfer*>(user);
    const std::string line(data, size * count);
    const std::size_t colon = line.find(':');
    if (line.rfind("HTTP/", 0) == 0) {  // a new response (after a redirect, too)
        t.seen.etag.clear(), t.seen.last_modified.clear(), t.seen.length = -1;
        const std::size_t space = line.find(' ');
        t.status = space == std::string::npos ? 0 : std::atol(line.c_str() + space + 1);
    } else if (colon != std::string::npos) {
        const std::string key = to_lower(trim_blanks(line.substr(0, colon)));
        const std::string value = trim_blanks(line.substr(colon + 1));
        if (key == "etag") t.seen.etag = value;
        if (key == "last-modified") t.seen.last_modified = value;
        if (key == "content-length") t.seen.length = std::atoll(value.c_str()) + (t.status == 206 ? t.resume_from : 0);
    } else if (trim_blanks(line).empty() && (t.status == 200 || t.status == 206) && !t.meta_path.empty()) {
        // The body follows. A whole new body supersedes the cached copy and
        // any partial one; its validators are kept first.
        if (t.status == 200) {
            std::error_code ec;
            std::filesystem::remove(t.complete_path, ec);
            if (t.body != nullptr && t.resume_from > 0) {
                std::fflush(t.body);
                if (ftruncate(fileno(t.body), 0) != 0) return 0;  // cannot restart: abort the transfer
                t.resume_from = 0;
            }
        }
        write_meta(t.meta_path, t.seen);
    }
    return size * count;
}

int on_progress(void* user, curl_off_t total, curl_off_t now, curl_off_t, curl_off_t) {
    Transfer& t = *static_cast<Transfer*>(user);
    if (!t.progress || total <= 0) return 0;
    std::fprintf(stderr, "\rglidepath: fetching %5.1f%% of %.1f MB   ", 100.0 * static_cast<double>(now) / static_cast<double>(total),
                 static_cast<double>(total) / 1e6);
    return 0;
}

long stall_seconds() {
    const char* s = std::getenv("GLIDEPATH_HTTP_STALL_S");
    const long v = s ? std::atol(s) : 60;
    return v > 0 ? v : 60;
}

}  // namespace

bool is_url(const std::string& input) { return input.rfind("http://", 0) == 0 || input.rfind("https://", 0) == 0; }

bool is_opendap(const std::string& input) {
    return is_url(input) && (input.find("/dodsC/") != std::string::npos || input.find("#mode=dap") != std::string::npos);
}

bool is_remote(const std::string& input) { return is_url(input) && !is_opendap(input); }

FetchReport fetch_remote_file(const std::string& url, bool progress) {
    static const CURLcode global = curl_global_init(CURL_GLOBAL_DEFAULT);
    if (global != CURLE_OK) throw InputError(url + ": cannot start libcurl");
    const std::string dir = cache_dir();
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir + ": cannot create the download cache (" + ec.message() + "); set GLIDEPATH_CACHE_DIR");
    const std::string key = dir + "/" + cache_key(url);
    const std::string complete = key + ".nc", partial = key + ".part", meta = key + ".meta";
    Validators cached = read_meta(meta);
    if (cached.url != url) cached = Validators{};
    const bool have_complete = cached.url == url && std::filesystem::exists(complete);
    const bool have_partial = !have_complete && cached.url == url && std::filesystem::exists(partial) &&
                              (!cached.etag.empty() || !cached.last_modified.empty());
    const long long partial_bytes = have_partial ? static_cast<long long>(std::filesystem::file_size(partial)) : 0;

    FetchReport report;
    report.local_path = complete;
    Transfer t;
    t.progress = progress && isatty(STDERR_FILENO);
    t.seen.url = url;
    t.meta_path = meta;
    t.complete_path = complete;
    t.resume_from = partial_bytes;
    CURL* curl = curl_easy_init();
    if (curl == nullptr) throw InputError(url + ": cannot start libcurl");
    struct curl_slist* headers = nullptr;
    const auto cleanup = [&] {
        if (t.body) std::fclose(t.body);
        t.body = nullptr;
        curl_slist_free_all(headers);
        curl_easy_cleanup(curl);
    };
    curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
    curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 1L);
    curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT, 30L);
    curl_easy_setopt(curl, CURLOPT_LOW_SPEED_LIMIT, 1L);
    curl_easy_setopt(curl, CURLOPT_LOW_SPEED_TIME, stall_seconds());
    curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, on_body);
    curl_easy_setopt(curl, CURLOPT_WRITEDATA, &t);
    curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, on_header);
    curl_easy_setopt(curl, CURLOPT_HEADERDATA, &t);
    curl_easy_setopt(curl, CURLOPT_NOPROGRESS, 0L);
    curl_easy_setopt(curl, CURLOPT_XFERINFOFUNCTION, on_progress);
    curl_easy_setopt(curl, CURLOPT_XFERINFODATA, &t);
    curl_easy_setopt(curl, CURLOPT_USERAGENT, "glidepath");
    if (have_complete) {
        // Revalidate: unchanged means nothing is transferred.
        if (!cached.etag.empty()) headers = curl_slist_append(headers, ("If-None-Match: " + cached.etag).c_str());
        if (!cached.last_modified.empty()) headers = curl_slist_append(headers, ("If-Modified-Since: " + cached.last_modified).c_str());
    } else if (have_partial) {
        curl_easy_setopt(curl, CURLOPT_RESUME_FROM_LARGE, static_cast<curl_off_t>(partial_bytes));
        const std::string validator = !cached.etag.empty() ? cached.etag : cached.last_modified;
        headers = curl_slist_append(headers, ("If-Range: " + validator).c_str());
    }
    curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
    // The body goes to the partial file (appended when resuming); an error
    // page or a 304 is dropped with it below.
    t.body = std::fopen(partial.c_str(), have_partial ? "ab" : "wb");
    if (t.body == nullptr) {
        cleanup();
        throw InputError(partial + ": cannot write the download");
    }
    const CURLcode code = curl_easy_perform(curl);
    long status = 0;
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &status);
    curl_off_t expected = -1;
    curl_easy_getinfo(curl, CURLINFO_CONTENT_LENGTH_DOWNLOAD_T, &expected);
    if (t.progress) std::fprintf(stderr, "\r%60s\r", "");
    std::fclose(t.body);
    t.body = nullptr;
    const std::string curl_error = curl_easy_strerror(code);
    cleanup();

    Validators now = t.seen;
    if (code == CURLE_OPERATION_TIMEDOUT) {
        throw InputError(url + ": timed out (" + curl_error + "); " + std::to_string(t.written) +
                         " bytes kept in the cache: run again to resume");
    }
    if (code != CURLE_OK && code != CURLE_PARTIAL_FILE && code != CURLE_HTTP_RETURNED_ERROR) {
        throw InputError(url + ": cannot fetch: " + curl_error);
    }
    if (status == 304 && have_complete) {
        std::filesystem::remove(partial, ec);
        report.from_cache = true;
        return report;
    }
    if (status >= 400 || status < 200 || status >= 300) {
        std::filesystem::remove(partial, ec);
        throw InputError(url + ": the server answered HTTP " + std::to_string(status) + (status == 404 ? " (not found)" : ""));
    }
    report.resumed = have_partial && status == 206;
    const long long on_disk = static_cast<long long>(std::filesystem::file_size(partial));
    now.length = expected >= 0 ? (status == 206 ? partial_bytes + expected : expected) : now.length;
    report.bytes_transferred = t.written;
    write_meta(meta, now);  // validators kept, so a cut-short body can be resumed
    if (code == CURLE_PARTIAL_FILE || (now.length >= 0 && on_disk != now.length)) {
        throw InputError(url + ": the transfer was cut short after " + std::to_string(on_disk) + " of " +
                         std::to_string(now.length) + " bytes; run again to resume");
    }
    std::filesystem::rename(partial, complete);
    return report;
}

std::vector<std::string> local_inputs(const std::vector<std::string>& inputs) {
    std::vector<std::string> local;
    for (const std::string& input : inputs) {
        if (!is_remote(input)) {
            local.push_back(input);
            continue;
        }
        const FetchReport r = fetch_remote_file(input, true);
        std::fprintf(stderr, "glidepath: %s: %s (%s)\n", input.c_str(),
                     r.from_cache ? "unchanged on the server, the cached copy used"
                                  : (r.resumed ? "resumed and fetched" : "fetched"),
                     r.local_path.c_str());
        local.push_back(r.local_path);
    }
    return local;
}

}  // namespace glidepath
