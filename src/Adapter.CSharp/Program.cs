return await MMIHosting.Adapter.AdapterCommandLine.RunAsync(args).ConfigureAwait(false);
