#pragma once
// A tiny CSV reader for the golden data (no quoting in these files).
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

struct CsvTable
{
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::map<std::string, std::size_t> index;

    explicit CsvTable(const std::string &path)
    {
        std::ifstream in(path);
        if (!in)
            throw std::runtime_error("cannot open " + path);
        std::string line;
        bool first = true;
        while (std::getline(in, line))
        {
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (line.empty())
                continue;
            std::vector<std::string> cells;
            std::stringstream ss(line);
            std::string c;
            while (std::getline(ss, c, ','))
                cells.push_back(c);
            if (first)
            {
                header = cells;
                for (std::size_t i = 0; i < header.size(); ++i)
                    index[header[i]] = i;
                first = false;
            }
            else
                rows.push_back(cells);
        }
    }
    std::size_t col(const std::string &name) const
    {
        auto it = index.find(name);
        if (it == index.end())
            throw std::runtime_error("no column " + name);
        return it->second;
    }
    double num(std::size_t row, const std::string &name) const
    {
        return std::stod(rows[row][col(name)]);
    }
    const std::string &str(std::size_t row, const std::string &name) const
    {
        return rows[row][col(name)];
    }
};
