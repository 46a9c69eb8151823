# placeholder scenario path for campaign-spec tests (campaign loading only checks it exists)
