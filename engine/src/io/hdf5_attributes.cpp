#include "disph/io/hdf5_attributes.hpp"

#include <stdexcept>

namespace disph::io::h5 {

namespace {

std::string attribute_where(const std::string& where, const std::string& name) {
    return where + " attribute \"" + name + "\"";
}

Handle open_attribute(hid_t loc, const std::string& name, const std::string& where) {
    if (!has_attribute(loc, name)) throw std::runtime_error(attribute_where(where, name) + ": missing attribute");
    return checked(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose, attribute_where(where, name),
                   "cannot open attribute");
}

hssize_t element_count(hid_t attr, const std::string& what) {
    Handle space = checked(H5Aget_space(attr), H5Sclose, what, "cannot get dataspace");
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 0) fail(what, "cannot count elements");
    return n;
}

}  // namespace

void write_numeric_attribute(hid_t loc, const std::string& name, hid_t file_t, hid_t mem_t, std::size_t n,
                             const void* data, const std::string& where) {
    const std::string what = attribute_where(where, name);
    const hsize_t dims[1] = {static_cast<hsize_t>(n)};
    Handle space = checked(H5Screate_simple(1, dims, nullptr), H5Sclose, what, "cannot create dataspace");
    Handle attr = checked(H5Acreate2(loc, name.c_str(), file_t, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                          what, "cannot create attribute");
    check(H5Awrite(attr.get(), mem_t, data), what, "cannot write attribute");
}

void write_string_attribute(hid_t loc, const std::string& name, std::string_view value, const std::string& where) {
    const std::string what = attribute_where(where, name);
    if (value.find('\0') != std::string_view::npos) throw std::runtime_error(what + ": string contains a NUL byte");
    Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, what, "cannot copy string type");
    check(H5Tset_size(type.get(), value.size() + 1), what, "cannot size string type");
    check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), what, "cannot set string padding");
    Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, what, "cannot create dataspace");
    Handle attr = checked(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                          H5Aclose, what, "cannot create attribute (too large for an object header?)");
    const std::string buffer(value);
    check(H5Awrite(attr.get(), type.get(), buffer.c_str()), what, "cannot write attribute");
}

bool has_attribute(hid_t loc, const std::string& name) {
    const htri_t exists = H5Aexists(loc, name.c_str());
    if (exists < 0) H5Eclear2(H5E_DEFAULT);
    return exists > 0;
}

std::size_t numeric_attribute_size(hid_t loc, const std::string& name, const std::string& where) {
    const std::string what = attribute_where(where, name);
    Handle attr = open_attribute(loc, name, where);
    Handle type = checked(H5Aget_type(attr.get()), H5Tclose, what, "cannot get datatype");
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) throw std::runtime_error(what + ": not a numeric attribute");
    return static_cast<std::size_t>(element_count(attr.get(), what));
}

void read_numeric_attribute(hid_t loc, const std::string& name, hid_t mem_t, void* out, const std::string& where) {
    const std::string what = attribute_where(where, name);
    Handle attr = open_attribute(loc, name, where);
    check(H5Aread(attr.get(), mem_t, out), what, "cannot read attribute");
}

std::vector<std::string> read_string_attribute_elements(hid_t loc, const std::string& name,
                                                        const std::string& where) {
    const std::string what = attribute_where(where, name);
    Handle attr = open_attribute(loc, name, where);
    Handle type = checked(H5Aget_type(attr.get()), H5Tclose, what, "cannot get datatype");
    if (H5Tget_class(type.get()) != H5T_STRING) throw std::runtime_error(what + ": not a string attribute");
    const auto n = static_cast<std::size_t>(element_count(attr.get(), what));
    std::vector<std::string> values;
    values.reserve(n);

    Handle mem = checked(H5Tcopy(H5T_C_S1), H5Tclose, what, "cannot copy string type");
    // h5py writes UTF-8 strings; HDF5 converts between ASCII and UTF-8 only when the charsets match.
    const H5T_cset_t cset = H5Tget_cset(type.get());
    if (cset < 0) fail(what, "cannot inspect string charset");
    check(H5Tset_cset(mem.get(), cset), what, "cannot set string charset");
    const htri_t variable = H5Tis_variable_str(type.get());
    if (variable < 0) fail(what, "cannot inspect string type");
    if (variable > 0) {
        check(H5Tset_size(mem.get(), H5T_VARIABLE), what, "cannot size string type");
        std::vector<char*> pointers(n, nullptr);
        check(H5Aread(attr.get(), mem.get(), pointers.data()), what, "cannot read attribute");
        for (char* s : pointers) {
            values.emplace_back(s != nullptr ? s : "");
            H5free_memory(s);
        }
        return values;
    }
    const std::size_t size = H5Tget_size(type.get());
    check(H5Tset_size(mem.get(), size), what, "cannot size string type");
    std::string buffer(n * size, '\0');
    check(H5Aread(attr.get(), mem.get(), buffer.data()), what, "cannot read attribute");
    const bool space_padded = H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD;
    for (std::size_t k = 0; k < n; ++k) {
        std::string s = buffer.substr(k * size, size);
        s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
        if (space_padded) s.erase(s.find_last_not_of(' ') + 1);
        values.push_back(std::move(s));
    }
    return values;
}

std::string read_string_attribute(hid_t loc, const std::string& name, const std::string& where) {
    auto values = read_string_attribute_elements(loc, name, where);
    return values.empty() ? std::string() : std::move(values.front());
}

}  // namespace disph::io::h5
