#include "apps/output/point_summary.h"

#include "coupling/point_fields.h"

#include <map>

namespace pdamp
{
  namespace
  {
    using coupling::FieldKind;
    using coupling::PointField;

    /// Adds each field's JSON value through `add(object, key, field)`, a key `a/b` into the
    /// object a (made in the order of its first field, added to `j` where its first field is).
    template <class Add>
    void add_json(JsonObject& j, const Add& add)
    {
      std::vector<std::string>          order; // top-level keys in field order
      std::map<std::string, JsonObject> nested;
      std::map<std::string, bool>       is_nested;
      std::vector<const PointField*>    top;
      for (const PointField& f : coupling::point_fields())
      {
        if (!f.json)
          continue;
        const std::string key   = f.json;
        const std::size_t slash = key.find('/');
        const std::string head  = key.substr(0, slash);
        if (!is_nested.count(head))
        {
          order.push_back(head);
          is_nested[head] = slash != std::string::npos;
          top.push_back(slash == std::string::npos ? &f : nullptr);
        }
        if (slash != std::string::npos)
          add(nested[head], key.substr(slash + 1), f);
      }
      for (std::size_t i = 0; i < order.size(); ++i)
      {
        if (is_nested[order[i]])
          j.add(order[i], nested[order[i]]);
        else
          add(j, order[i], *top[i]);
      }
    }

    bool is_code(const FieldKind k)
    {
      return k == FieldKind::flag || k == FieldKind::start || k == FieldKind::regime || k == FieldKind::fill_model;
    }
  } // namespace

  JsonObject point_summary(const coupling::PointResult& r)
  {
    JsonObject j;
    add_json(j, [&r](JsonObject& o, const std::string& key, const PointField& f) {
      const double v = f.get(r);
      switch (f.kind)
      {
        case FieldKind::real: o.add(key, v); break;
        case FieldKind::count: o.add(key, static_cast<unsigned long long>(v)); break;
        case FieldKind::flag: o.add(key, v > 0.5); break;
        case FieldKind::start: o.add(key, option_keyword(r.start)); break;
        case FieldKind::regime: o.add(key, option_keyword(r.regime)); break;
        case FieldKind::fill_model: o.add(key, option_keyword(r.fill_model)); break;
      }
    });
    return j;
  }

  void write_point(ResultsFile& f, const std::string& g, const coupling::PointResult& r)
  {
    for (const PointField& field : coupling::point_fields())
      if (field.dataset)
        f.write_scalar(g + "/" + field.dataset, field.get(r), field.unit);
  }

  void add_point_arrays(JsonObject& j, const std::vector<coupling::PointResult>& points)
  {
    add_json(j, [&points](JsonObject& o, const std::string& key, const PointField& f) {
      std::vector<double> values;
      for (const coupling::PointResult& r : points)
        values.push_back(f.get(r));
      o.add(key, values);
    });
  }

  void write_point_arrays(ResultsFile& f, const std::string& g, const std::vector<coupling::PointResult>& points)
  {
    for (const PointField& field : coupling::point_fields())
    {
      if (!field.dataset)
        continue;
      const std::string name = g + "/" + field.dataset;
      if (is_code(field.kind))
      {
        std::vector<int> values;
        for (const coupling::PointResult& r : points)
          values.push_back(static_cast<int>(field.get(r)));
        f.write_integers(name, values, field.unit);
      }
      else
      {
        std::vector<double> values;
        for (const coupling::PointResult& r : points)
          values.push_back(field.get(r));
        f.write(name, values, field.unit);
      }
    }
  }
} // namespace pdamp
