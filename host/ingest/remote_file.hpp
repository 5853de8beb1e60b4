// Forecasts served over HTTP(S) (THREDDS file servers, cloud buckets):
// `tiles`, `plan` and `sim` take an http:// or https:// URL of a netCDF file.
// It is fetched with libcurl into a cache keyed by the URL, kept with its
// validators (ETag, Last-Modified): a second run asks the server whether it
// changed and transfers nothing if not; an interrupted transfer is resumed
// (Range with If-Range); HTTP errors, time-outs and a body cut short are
// refused naming the URL. Then it is read as a local file.
//
// The cache: $GLIDEPATH_CACHE_DIR, else $XDG_CACHE_HOME/glidepath, else
// ~/.cache/glidepath; per URL KEY.nc (complete), KEY.part (being fetched)
// and KEY.meta (URL and validators). Time-outs: 30 s to connect, and a
// transfer slower than 1 byte/s for $GLIDEPATH_HTTP_STALL_S (default 60) s.
#pragma once

#include <string>
#include <vector>

namespace glidepath {

// An http(s):// URL (fetched), or an OPeNDAP one (`/dodsC/` in it, or
// netCDF-C's `#mode=dap2`/`#mode=dap4` fragment), passed to netCDF-C as it is:
// untested here, as no OPeNDAP server can run on this machine.
bool is_url(const std::string& input);
bool is_opendap(const std::string& input);
bool is_remote(const std::string& input);  // a URL fetched into the cache: is_url and not is_opendap

struct FetchReport {
    std::string local_path;
    bool from_cache = false;       // the server said it had not changed (nothing transferred)
    bool resumed = false;          // a partial earlier transfer was continued
    long long bytes_transferred = 0;
};

// The local copy of `url`, fetched or revalidated (InputError on failure).
FetchReport fetch_remote_file(const std::string& url, bool progress);

// `inputs` with every URL replaced by its local copy.
std::vector<std::string> local_inputs(const std::vector<std::string>& inputs);

}  // namespace glidepath
